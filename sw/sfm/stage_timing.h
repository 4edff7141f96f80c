#pragma once
// The stages of `covis sfm` and how they are timed; the table they make is sw/core/stage_table.h's.

#include <array>
#include <chrono>
#include <string>
#include <vector>

#include "sw/core/accel_stats.h"
#include "sw/core/cpu_clock.h"
#include "sw/core/stage_table.h"

namespace covis::sfm {

// The per-stage table of the CubeSat reference system.
enum class Stage { kDetection, kMatching, kSelection, kEssential, kTriangulation, kPnp, kEgoMotion, kBundleAdjustment, kCount };
inline constexpr int kStageCount = static_cast<int>(Stage::kCount);
const char* StageName(Stage stage);

// Accumulates per-frame stage times; Table() turns them into per-frame means.
class StageTimer {
 public:
  void Add(Stage stage, double seconds) { sums_[static_cast<int>(stage)] += seconds; }
  // One call of the stage's kernel: `stats` says where it ran; `host_seconds` is its host CPU time.
  void AddAccel(Stage stage, const AccelRunStats& stats, double host_seconds) {
    accel_[static_cast<int>(stage)].Add(stats, host_seconds);
  }
  const AccelStageSums& accel(Stage stage) const { return accel_[static_cast<int>(stage)]; }
  void EndFrame(double total_cpu_seconds, double wall_seconds) {
    total_ += total_cpu_seconds;
    wall_ += wall_seconds;
    ++frames_;
  }
  int frames() const { return frames_; }
  double MeanTotal() const { return frames_ ? total_ / frames_ : 0; }
  double MeanWall() const { return frames_ ? wall_ / frames_ : 0; }  // elapsed time, inflated by machine load
  std::vector<StageRecord> Table() const;
  // Every stage and the total in host CPU time, as the path `path` ran them.
  StageTable HostTable(const std::string& path) const;

 private:
  std::array<double, kStageCount> sums_{};
  std::array<AccelStageSums, kStageCount> accel_{};
  double total_ = 0, wall_ = 0;
  int frames_ = 0;
};

// The accelerated path of a run whose front end has no accelerator: detection and matching are "n/a (no
// accelerator)", the other stages are the software path's host times.
StageTable AcceleratedPlaceholder(const StageTable& software, const std::string& why = "no accelerator");

// The accelerated path of a run made with an accelerated front end: detection and matching where their calls ran
// (PlaceKernelStages: fabric time from the twin, host time of board calls), the other stages in host CPU time of
// the same run. A kernel stage whose calls all ran on software is n/a with its `why` (e.g. "ORB accelerator not
// available: ...").
StageTable AcceleratedTable(const StageTimer& timer, const std::string& detection_why, const std::string& matching_why);

class ScopedTimer {
 public:
  ScopedTimer(StageTimer* timer, Stage stage) : timer_(timer), stage_(stage), start_(ProcessCpuClock::now()) {}
  ~ScopedTimer() { timer_->Add(stage_, std::chrono::duration<double>(ProcessCpuClock::now() - start_).count()); }
  ScopedTimer(const ScopedTimer&) = delete;
  ScopedTimer& operator=(const ScopedTimer&) = delete;

 private:
  StageTimer* timer_;
  Stage stage_;
  ProcessCpuClock::time_point start_;
};

}  // namespace covis::sfm
