#pragma once
// ORB extraction on the two ORB IPs (orb_level_accel, orb_patch_accel): the frame schedule of docs/kernels/orb.md
// ("Hardware: two IPs and the frame schedule") written once, and covis::Orb's accelerated engine on it.
//
// RunOrbFrame runs one frame on anything with the ORB driver's calls (drivers/orb/orb_driver.h): the driver on
// the board or the twin, or the C-simulation of the HLS kernels (sim/orb/orb_csim.h). The streaming pass of level
// k+1 runs on orb_level while the ARM selects level k's keypoints and orb_patch scores and describes them; the
// vision side (frame plan, mask pyramid, selection, assembly, the check of every record) is here, the driver only
// moves buffers and records. The result is bit-identical to ExtractOrbGolden.
//
// OrbAccelEngine is covis::Orb's backend for every accelerated choice (OrbBackend::Create): it runs RunOrbFrame
// on the driver through accel::KernelFallback, so an absent or failing accelerator means one warning and the
// golden model from then on, with the same words as every kernel.

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/orb/orb_driver.h"
#include "drivers/orb/orb_records.h"
#include "sw/accel/accelerator.h"
#include "sw/accel/kernel_fallback.h"
#include "sw/core/accel_stats.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/orb/orb_backend.h"
#include "sw/orb/orb_frame_plan.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/orb_select.h"
#include "sw/orb/orientation.h"

namespace covis {

static_assert(kOrbMaxLevelSide == static_cast<int>(drivers::kOrbMaxLevelSide));
static_assert(kOrbDescriptorBytes == static_cast<int>(drivers::kOrbRecordDescriptorBytes));
static_assert(kOrbAngleBins == static_cast<int>(drivers::kOrbRecordAngleBins));

// What one frame cost. The per-phase cycles are the IPs' own CYCLES registers (start to done, on the board too;
// the C-simulation's loop counts); the frame's cycles come from the twin's clock (zero on the board).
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
  double arm_seconds = 0.0;   // host CPU time of the ARM steps (plan, upload, selection, checks), not in `cycles`
  std::vector<OrbLevelRun> levels;  // the levels that ran (OrbFramePlan::active_levels)

  double fabric_seconds() const { return clock_hz > 0 ? static_cast<double>(cycles) / clock_hz : 0.0; }
};

namespace orb_frame {

// InputError for what the golden model refuses, checked first and worded the same.
inline void CheckInput(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options) {
  options.Check();
  CheckGray8(gray, "ORB input");
  if (mask.empty()) return;
  CheckGray8(mask, "ORB mask");
  if (mask.size() != gray.size()) {
    throw InputError("ORB mask is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
                     " but the image is " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows));
  }
}

// A level's resize taps as orb_level's coefficient words.
inline std::vector<uint32_t> CoefWords(const std::vector<OrbResizeTap>& taps) {
  std::vector<uint32_t> words(taps.size());
  for (size_t i = 0; i < taps.size(); ++i) words[i] = drivers::PackOrbResizeCoef(taps[i].index0, taps[i].weight1);
  return words;
}

// The level passes of the plan's active levels as the driver takes them (taps packed into coefficient words;
// the last active level does not resize).
inline drivers::OrbFrameShape ShapeOf(const OrbFramePlan& plan) {
  drivers::OrbFrameShape shape;
  shape.edge = static_cast<uint32_t>(plan.options.edge_threshold);
  for (int k = 0; k < plan.active_levels; ++k) {
    const OrbLevelPlan& lp = plan.levels[k];
    drivers::OrbLevelShape level;
    level.width = static_cast<uint32_t>(lp.size.width);
    level.height = static_cast<uint32_t>(lp.size.height);
    if (k + 1 < plan.active_levels) {
      level.next_width = static_cast<uint32_t>(lp.next_size.width);
      level.next_height = static_cast<uint32_t>(lp.next_size.height);
      level.coef_words = CoefWords(lp.resize_taps);
    }
    shape.levels.push_back(std::move(level));
  }
  return shape;
}

inline std::vector<FastCorner> ToFastCorners(const std::vector<drivers::OrbCornerRecord>& records) {
  std::vector<FastCorner> corners(records.size());
  for (size_t i = 0; i < records.size(); ++i) corners[i] = FastCorner{records[i].x, records[i].y, records[i].score};
  return corners;
}

inline std::vector<drivers::OrbCornerRecord> ToRecords(const std::vector<FastCorner>& corners) {
  std::vector<drivers::OrbCornerRecord> records(corners.size());
  for (size_t i = 0; i < corners.size(); ++i) records[i] = {corners[i].x, corners[i].y, corners[i].score};
  return records;
}

inline std::vector<drivers::OrbCornerRecord> ToRecords(const std::vector<OrbKeypoint>& keypoints) {
  std::vector<drivers::OrbCornerRecord> records(keypoints.size());
  for (size_t i = 0; i < keypoints.size(); ++i) records[i] = {keypoints[i].x, keypoints[i].y, keypoints[i].fast_score};
  return records;
}

// The describe records of level k as the assembly takes them. The bin is a pure function of the moments: a record
// where they disagree was not written correctly, and is a DeviceError at `place(i)`.
template <class Place>
std::vector<OrbDescribed> ToDescribed(const std::vector<drivers::OrbDescribeRecord>& records, Place&& place) {
  std::vector<OrbDescribed> described(records.size());
  for (size_t i = 0; i < records.size(); ++i) {
    const drivers::OrbDescribeRecord& r = records[i];
    if (std::abs(r.m10) > kOrbMomentBound || std::abs(r.m01) > kOrbMomentBound ||
        QuantizeOrbAngle(r.m10, r.m01) != r.angle_bin) {
      throw DeviceError(place(i) + " (m10 " + std::to_string(r.m10) + ", m01 " + std::to_string(r.m01) + ", bin " +
                        std::to_string(r.angle_bin) + ") is not self-consistent");
    }
    described[i].moments = OrbMoments{r.m10, r.m01};
    described[i].angle_bin = r.angle_bin;
    std::copy(r.descriptor, r.descriptor + kOrbDescriptorBytes, described[i].descriptor);
  }
  return described;
}

// ARM-side work between register accesses: its host CPU time is reported apart from the fabric cycles.
class ArmTimer {
 public:
  explicit ArmTimer(double* total) : total_(total), start_(ThreadCpuSeconds()) {}
  ~ArmTimer() { *total_ += ThreadCpuSeconds() - start_; }
  ArmTimer(const ArmTimer&) = delete;
  ArmTimer& operator=(const ArmTimer&) = delete;

 private:
  static double ThreadCpuSeconds() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
  }
  double* total_;
  double start_;
};

}  // namespace orb_frame

// Level k's keypoints from its corners, on `ips`: the candidates (mask, best 2N by FAST score), orb_patch's Harris
// pass, the keypoints (best N by Harris), orb_patch's describe pass, the check of every record.
template <class Ips>
OrbLevelOutput SelectAndDescribeLevel(Ips& ips, int k, const drivers::OrbLevelPass& pass, const OrbLevelPlan& plan,
                                      const cv::Mat& level_mask, OrbLevelRun* run, double* arm_seconds) {
  run->stream_cycles = pass.cycles;
  run->corners = pass.corners.size();
  std::vector<FastCorner> candidates;
  std::vector<drivers::OrbCornerRecord> list;
  {
    orb_frame::ArmTimer arm(arm_seconds);
    candidates = SelectOrbCandidates(orb_frame::ToFastCorners(pass.corners), level_mask, plan.budget);
    list = orb_frame::ToRecords(candidates);
  }
  run->candidates = candidates.size();
  const drivers::OrbHarrisPass harris = ips.RunHarris(k, list);
  run->harris_cycles = harris.cycles;
  OrbLevelOutput out;
  {
    orb_frame::ArmTimer arm(arm_seconds);
    out.keypoints = SelectOrbByHarris(k, candidates, harris.scores, plan.budget);
    list = orb_frame::ToRecords(out.keypoints);
  }
  run->keypoints = out.keypoints.size();
  const drivers::OrbDescribePass described = ips.RunDescribe(k, list);
  run->describe_cycles = described.cycles;
  orb_frame::ArmTimer arm(arm_seconds);
  out.described = orb_frame::ToDescribed(described.records, [&](size_t i) { return ips.DescribeRecordPlace(k, i); });
  return out;
}

// One frame through the accelerated schedule on `ips`: drivers::OrbDriver, sim::OrbCsimIps, or anything with
// their calls (CheckImageSize, Prepare, LoadImage, StartLevel, WaitLevel, RunHarris, RunDescribe,
// DescribeRecordPlace). Equals ExtractOrbGolden(gray, mask, options). InputError for bad input exactly as the
// golden model (checked first); DeviceError when `ips` cannot take the frame or fail. `stats` (optional) gets the
// per-level counts and cycles, the ARM time and the host wall time.
template <class Ips>
OrbFeatures RunOrbFrame(Ips& ips, const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options,
                        OrbRunStats* stats = nullptr) {
  orb_frame::CheckInput(gray, mask, options);
  // The golden model takes any size; the IPs' record fields and line buffers do not: software runs it.
  ips.CheckImageSize(static_cast<uint32_t>(gray.cols), static_cast<uint32_t>(gray.rows));
  OrbRunStats run;
  const auto wall_start = std::chrono::steady_clock::now();
  OrbFramePlan plan;
  std::vector<cv::Mat> masks;
  {
    orb_frame::ArmTimer arm(&run.arm_seconds);
    plan = MakeOrbFramePlan(gray.size(), options);  // InputError for too many levels, as BuildOrbPyramid
    masks = BuildOrbMaskPyramid(mask, options);
    ips.Prepare(orb_frame::ShapeOf(plan));
  }
  const int active = plan.active_levels;
  const uint32_t threshold = static_cast<uint32_t>(options.fast_threshold);
  run.levels.resize(active);
  std::vector<OrbLevelOutput> outputs(active);
  if (active > 0) {
    {
      orb_frame::ArmTimer arm(&run.arm_seconds);
      ips.LoadImage(gray.ptr<uint8_t>(0), gray.step);
    }
    ips.StartLevel(0, threshold);
    for (int k = 0; k < active; ++k) {
      const drivers::OrbLevelPass pass = ips.WaitLevel(k);
      // Level k+1's pass overlaps everything of level k below (ARM selection, both patch passes).
      if (k + 1 < active) ips.StartLevel(k + 1, threshold);
      run.levels[k].size = plan.levels[k].size;
      outputs[k] = SelectAndDescribeLevel(ips, k, pass, plan.levels[k], masks.empty() ? cv::Mat() : masks[k],
                                          &run.levels[k], &run.arm_seconds);
    }
  }
  OrbFeatures features;
  {
    orb_frame::ArmTimer arm(&run.arm_seconds);
    features = AssembleOrbFeatures(outputs);
  }
  run.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (stats) *stats = std::move(run);
  return features;
}

// Where every ORB engine's IPs are: the level IP names the device, the twin's PL top is "orb".
accel::KernelSite OrbKernelSite();

// covis::Orb's accelerated backend: RunOrbFrame on the ORB driver through accel::KernelFallback. Both IPs are
// opened (and their identity checked) when the engine is made, if its accelerator has a platform for them; a
// mismatch there is the engine's first fault, reported when it first extracts. Describe of given keypoints always
// runs the golden model: the patch IP measures each keypoint's angle itself, a caller's angles cannot be fed to it.
class OrbAccelEngine final : public OrbBackend {
 public:
  // `accelerator` null: software only (as --accel off). The driver's timeout is the accelerator's.
  OrbAccelEngine(const OrbOptions& options, std::shared_ptr<accel::Accelerator> accelerator);
  ~OrbAccelEngine() override;

  std::string Name() const override;
  OrbFeatures Extract(const cv::Mat& gray, const cv::Mat& mask) override;
  OrbFeatures Describe(const cv::Mat& gray, const std::vector<OrbKeypoint>& keypoints) override;
  // Backend, frame cycles and clock of the last Extract, with phases level<k>.stream / .harris / .describe when it
  // ran on the fabric; backend "software" otherwise.
  AccelRunStats LastRun() const override;

  const OrbOptions& options() const { return options_; }
  // The detailed record of the last Extract that ran on the fabric (empty after a software call).
  const OrbRunStats& last_frame() const { return last_frame_; }
  const accel::KernelFallback& fallback() const { return fallback_; }
  // Whether both IPs answered when the engine was made (false: every call runs in software).
  bool accelerated() const;
  // The platform the engine's driver runs on (nullptr when it has none), for tools that reach through to the twin.
  drivers::Platform* platform() const { return platform_; }

 private:
  // Opens the driver on platform_ (identity check, interrupt setup), again after a fault reset the PL.
  void OpenDriver();

  OrbOptions options_;
  accel::KernelFallback fallback_;
  drivers::Platform* platform_ = nullptr;
  std::unique_ptr<drivers::OrbDriver> driver_;
  std::string open_error_;  // why the driver could not open (raised at the first Extract)
  int driver_faults_ = 0;   // fallback_.faults() when driver_ was opened
  OrbRunStats last_frame_;
  bool extracted_ = false;
  bool described_in_software_ = false;
};

}  // namespace covis
