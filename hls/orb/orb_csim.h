#pragma once
// Host side of the two ORB kernels: runs orb_level_accel / orb_patch_accel as C-simulation against a flat bus memory
// with the raw register values (what the driver writes), per-phase conveniences on cv::Mat, and the whole frame
// through the accelerated schedule (ExtractOrbHls). The kernels see 64-bit words; these wrappers copy the buffers a
// run touches in and out of the memory, so the memory needs no particular alignment on the host.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "regs/orb_level_consts.h"
#include "sw/fast/fast9.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_records.h"

namespace covis {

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
  std::vector<FastCorner> corners;  // edge-filtered, raster order (== DetectOrbLevelCorners without a mask)
  cv::Mat blurred;                  // == GaussianBlur7(level)
  cv::Mat next;                     // == ResizeLinearExact(level, next_size); empty when next_size is (0, 0)
  uint32_t corner_count = 0;
  uint32_t cycles = 0;
};
OrbLevelCsimOutput RunOrbLevelOnImage(const cv::Mat& level, int threshold, int edge, cv::Size next_size,
                                      const std::vector<uint32_t>& resize_coefs);

// mode 0: HarrisScore of each corner (x, y) on `level`.
std::vector<int64_t> RunOrbHarrisOnImage(const cv::Mat& level, const std::vector<FastCorner>& corners,
                                         uint32_t* cycles = nullptr);
// mode 1: moments, angle bin and descriptor of each keypoint (level, x, y used) on `level` / `blurred`.
std::vector<OrbDescribeRecord> RunOrbDescribeOnImage(const cv::Mat& level, const cv::Mat& blurred,
                                                     const std::vector<OrbKeypoint>& keypoints,
                                                     uint32_t* cycles = nullptr);

// --- The whole frame --------------------------------------------------------------------------------------------

struct OrbHlsLevelStats {
  uint32_t corners = 0;     // orb_level's corner_count
  uint32_t candidates = 0;  // after the mask and the 2N cut (orb_patch mode 0 work)
  uint32_t keypoints = 0;   // after the N cut (mode 1 work)
  uint32_t level_cycles = 0, harris_cycles = 0, describe_cycles = 0;  // kernel loop counts, not RTL cycles
};
struct OrbHlsFrame {
  OrbFeatures features;
  std::vector<OrbHlsLevelStats> levels;
};

// The accelerated schedule of docs/kernels/orb.md with both kernels as C-simulation and the ARM steps of
// sw/orb/orb_select.h: equals ExtractOrbGolden(gray, mask, options) bit for bit (orb_hls_test). Throws InputError
// for bad input (as ExtractOrbGolden), DeviceError if a kernel reports an error status (e.g. a level wider than
// COVIS_ORB_MAX_WIDTH).
OrbHlsFrame ExtractOrbHls(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options);

}  // namespace covis
