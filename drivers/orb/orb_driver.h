#pragma once
// Driver of the two ORB IPs (hw/ip/orb: orb_level_accel, orb_patch_accel; hls/orb) written only against the device
// interface and the constants generated from their register descriptions, so the same code runs on the board and in
// the twin. It runs the frame schedule of docs/kernels/orb.md ("Hardware: two IPs and the frame schedule"): the
// streaming pass of level k+1 runs on orb_level while the ARM selects level k's keypoints and orb_patch scores and
// describes them. The result is bit-identical to ExtractOrbGolden.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/device/device.h"
#include "drivers/orb/orb_ip.h"
#include "sw/core/accel_stats.h"
#include "sw/orb/orb_frame_plan.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_options.h"

namespace covis::drivers {

struct OrbDriverOptions {
  std::string level_device = "orb_level_accel";
  std::string patch_device = "orb_patch_accel";
  // Per IP run (one level pass, one Harris or describe list). Board: wall time; twin: fabric time.
  std::chrono::microseconds timeout{200'000};

  void Check() const;  // InputError naming the field
};

// What one frame cost. Fabric cycles come from the twin's clock (zero on the board); the per-phase cycles are the
// IPs' own CYCLES registers (start to done), so they exist on the board too.
struct OrbLevelRun {
  cv::Size size;
  uint64_t stream_cycles = 0;    // orb_level on this level (corners, blur, next level)
  uint64_t harris_cycles = 0;    // orb_patch mode 0
  uint64_t describe_cycles = 0;  // orb_patch mode 1
  size_t corners = 0, candidates = 0, keypoints = 0;
};

struct OrbRunStats {
  uint64_t cycles = 0;  // twin: first register access of the frame to the last, transfers included
  double clock_hz = 0.0;
  double wall_seconds = 0.0;  // host wall time of the frame (twin: the simulation's own time)
  double arm_seconds = 0.0;   // host CPU time of the ARM steps (selection, assembly, copies), not in `cycles`
  std::vector<OrbLevelRun> levels;  // the levels that ran (OrbFramePlan::active_levels)

  double fabric_seconds() const { return clock_hz > 0 ? static_cast<double>(cycles) / clock_hz : 0.0; }
};

class OrbDriver {
 public:
  // Opens both IPs and checks their ID and VERSION registers: DeviceError on a mismatch or when one is missing.
  OrbDriver(Platform& platform, const OrbDriverOptions& options);
  ~OrbDriver();

  // ExtractOrbGolden on the accelerator. InputError for bad input exactly as the golden model (checked first);
  // DeviceError when the IPs cannot take the frame (size limits, DMA region, 32-bit bus addresses: all checked
  // before a register is written) or fail (timeout, status bits, records that cannot be right).
  OrbFeatures Extract(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options);

  // Acknowledges pending interrupts of both IPs (after the PL was reset).
  void SoftReset();

  const OrbRunStats& last_run() const { return last_run_; }
  // The same as the record every accelerated kernel shares; backend is the platform's name.
  AccelRunStats last_accel_run() const;
  uint32_t max_width() const { return max_width_; }
  uint32_t max_height() const { return max_height_; }
  uint32_t level_version() const { return level_->version(); }
  uint32_t patch_version() const { return patch_->version(); }

 private:
  struct Buffers;
  void Prepare(const OrbFramePlan& plan);
  void CheckBuffer(const DmaBuffer& buffer, size_t bytes, const std::string& what) const;
  void EnsurePatchCapacity(size_t keypoints);
  void StartLevel(int k);
  void WaitLevel(int k, std::vector<FastCorner>* corners);
  void RunPatch(int k, uint32_t mode, const std::vector<uint32_t>& records, size_t record_bytes,
                std::vector<uint8_t>* out);

  Platform& platform_;
  OrbDriverOptions options_;
  std::unique_ptr<OrbIp> level_, patch_;
  uint32_t max_width_ = 0, max_height_ = 0;
  std::unique_ptr<Buffers> buffers_;
  OrbRunStats last_run_;
  std::string platform_name_;
  int fast_threshold_ = 20;
};

}  // namespace covis::drivers
