#pragma once
// Host side of the two ORB HLS kernels (hls/orb): orb_level_accel / orb_patch_accel run as C-simulation against a
// flat bus memory with the raw register values (what the driver writes), per-phase conveniences on cv::Mat, and
// OrbCsimIps, both kernels behind the
// calls of the ORB driver (drivers/orb/orb_driver.h) on a memory of their own, so the one frame schedule
// (sw/orb/orb_accel_engine.h) runs the HLS kernels exactly as it runs the IPs. The kernels see 64-bit words; these
// wrappers copy the buffers a run touches in and out of the memory, so the memory needs no particular alignment
// on the host.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/orb/orb_driver.h"
#include "regs/orb_level_consts.h"

namespace covis::sim {

// A bus memory: bus address `base` is data[0], `size` bytes.
struct OrbBusMemory {
  uint8_t* data = nullptr;
  size_t size = 0;
  uint64_t base = 0;
};

// orb_level's argument registers (hw/ip/orb/data/orb_level.regs.json), in register order.
struct OrbLevelRegs {
  uint32_t src_addr = 0, src_stride = 0, width = 0, height = 0;
  uint32_t threshold = regs::orb_level::kDefaultThreshold, edge = regs::orb_level::kDefaultEdge;
  uint32_t corner_addr = 0, corner_capacity = 0, blur_addr = 0, blur_stride = 0;
  uint32_t next_addr = 0, next_stride = 0, next_width = 0, next_height = 0, coef_addr = 0;
};
struct OrbLevelOutRegs {
  uint32_t corner_count = 0;
  uint32_t status = 0;  // kOrbLevelStatus* (hls/orb/orb_types.h) = the regs.json status fields
  uint32_t cycles = 0;  // the kernel's loop-iteration count (orb_level_accel.h), not an RTL measurement
};

// orb_patch's argument registers (hw/ip/orb/data/orb_patch.regs.json).
struct OrbPatchRegs {
  uint32_t mode = 0, level_addr = 0, level_stride = 0, blur_addr = 0, blur_stride = 0, width = 0, height = 0;
  uint32_t kp_addr = 0, kp_count = 0, out_addr = 0;
};
struct OrbPatchOutRegs {
  uint32_t status = 0;  // kOrbPatchStatus*
  uint32_t cycles = 0;  // modelled (orb_patch_accel.h)
};

// One run of each kernel on `memory`. Like the IPs: parameter and alignment errors end the run before any memory
// traffic. A buffer outside `memory` (a bus error on hardware) gives axi_error, also without touching memory (the
// RTL would complete its bursts and answer the same bit). Buffers are whole 64-bit words: rows
// ((height - 1) * stride + 8 * ceil(width / 8) bytes), corner records 8 * ceil(capacity / 2) bytes, coefficient
// words 8 * ceil((next_width + next_height) / 2) bytes, keypoint records 8 * ceil(kp_count / 2) bytes.
OrbLevelOutRegs RunOrbLevelCsim(const OrbBusMemory& memory, const OrbLevelRegs& regs);
OrbPatchOutRegs RunOrbPatchCsim(const OrbBusMemory& memory, const OrbPatchRegs& regs);

// --- Per-phase conveniences on images (their own memory; throw DeviceError on a non-zero status) ---------------

struct OrbLevelCsimOutput {
  std::vector<drivers::OrbCornerRecord> corners;  // edge-filtered, raster order (== DetectOrbLevelCorners unmasked)
  cv::Mat blurred;                                // == GaussianBlur7(level)
  cv::Mat next;                                   // == ResizeLinearExact(level, next_size); empty for (0, 0)
  uint32_t corner_count = 0;
  uint32_t cycles = 0;
};
// `coef_words`: next_size.width + next_size.height coefficient words (drivers::PackOrbResizeCoef).
OrbLevelCsimOutput RunOrbLevelOnImage(const cv::Mat& level, int threshold, int edge, cv::Size next_size,
                                      const std::vector<uint32_t>& coef_words);

// mode 0: HarrisScore of each corner (x, y) on `level`.
std::vector<int64_t> RunOrbHarrisOnImage(const cv::Mat& level, const std::vector<drivers::OrbCornerRecord>& corners,
                                         uint32_t* cycles = nullptr);
// mode 1: moments, angle bin and descriptor of each keypoint (x, y used) on `level` / `blurred`.
std::vector<drivers::OrbDescribeRecord> RunOrbDescribeOnImage(const cv::Mat& level, const cv::Mat& blurred,
                                                              const std::vector<drivers::OrbCornerRecord>& keypoints,
                                                              uint32_t* cycles = nullptr);

// --- The whole frame ---------------------------------------------------------------------------------------------

// Both kernels with the ORB driver's calls (see drivers::OrbDriver for each), on a private bus memory laid out as
// the driver lays out its DMA buffers. A level pass runs when it is started; its results are read when it is
// waited for. A non-zero status is a DeviceError naming the kernel and the pass; cycles are the kernels' loop
// counts. The kernels' line buffers are COVIS_ORB_MAX_WIDTH x COVIS_ORB_MAX_HEIGHT (hls/orb/orb_types.h).
class OrbCsimIps {
 public:
  void CheckImageSize(uint32_t width, uint32_t height) const;
  void Prepare(const drivers::OrbFrameShape& shape);
  void LoadImage(const uint8_t* pixels, size_t step);
  void StartLevel(int k, uint32_t threshold);
  drivers::OrbLevelPass WaitLevel(int k);
  drivers::OrbHarrisPass RunHarris(int k, const std::vector<drivers::OrbCornerRecord>& keypoints);
  drivers::OrbDescribePass RunDescribe(int k, const std::vector<drivers::OrbCornerRecord>& keypoints);
  std::string DescribeRecordPlace(int k, size_t i) const;

 private:
  struct Level {
    uint32_t image = 0, blur = 0, corners = 0, coefs = 0;  // bus addresses
    uint32_t stride = 0, corner_capacity = 0;
    OrbLevelOutRegs result;
  };
  uint32_t Allocate(size_t bytes);
  uint8_t* At(uint32_t address);
  OrbBusMemory Bus();
  OrbPatchOutRegs RunPatch(int k, uint32_t mode, const std::vector<drivers::OrbCornerRecord>& keypoints,
                           size_t record_bytes, const char* what);

  drivers::OrbFrameShape shape_;
  std::vector<Level> levels_;
  std::vector<uint8_t> memory_;
  size_t frame_bytes_ = 0;  // the frame's buffers; patch lists and records follow them
  uint32_t records_ = 0;    // the last patch pass's output
};

}  // namespace covis::sim
