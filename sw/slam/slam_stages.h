#pragma once
// The stages of `covis slam` and how they are timed; the table they make, its time kinds and file layout
// (stages.csv, stages.json) are sw/core/stage_table.h's, as for `covis sfm`.

#include <array>
#include <string>

#include "sw/core/accel_stats.h"
#include "sw/core/stage_table.h"

namespace covis::slam {

enum class Stage { kDetection, kMatching, kLifting, kMotion, kGraph, kMap, kCount };
inline constexpr int kStageCount = static_cast<int>(Stage::kCount);
const char* StageName(Stage stage);

class StageTimer {
 public:
  void Add(Stage stage, double seconds) { sums_[static_cast<int>(stage)] += seconds; }
  // One call of the stage's kernel: where it ran (`stats`) and its host CPU time.
  void AddAccel(Stage stage, const AccelRunStats& stats, double host_seconds) {
    accel_[static_cast<int>(stage)].Add(stats, host_seconds);
  }
  // Host CPU time of everything the pipeline did for the run (stages and bookkeeping), and its elapsed time.
  void AddTotal(double cpu_seconds, double wall_seconds) {
    total_ += cpu_seconds;
    wall_ += wall_seconds;
  }
  void EndFrame() { ++frames_; }
  int frames() const { return frames_; }
  double Sum(Stage stage) const { return sums_[static_cast<int>(stage)]; }
  double TotalSum() const { return total_; }
  double WallSum() const { return wall_; }
  const AccelStageSums& accel(Stage stage) const { return accel_[static_cast<int>(stage)]; }

 private:
  std::array<double, kStageCount> sums_{};
  std::array<AccelStageSums, kStageCount> accel_{};
  double total_ = 0, wall_ = 0;
  int frames_ = 0;
};

// Host CPU means per frame (graph optimisation and map insertion run once at the end; they are spread over the
// frames like everything else).
StageTable SoftwareTable(const StageTimer& timer);
// Detection and matching where their calls ran (PlaceKernelStages: fabric time on the twin, host time of board
// calls), the other stages in host CPU time of the same run; a kernel stage that ran on software is n/a with `why`.
StageTable AcceleratedTable(const StageTimer& timer, const std::string& why);
// The accelerated column of a software-only run: detection and matching n/a.
StageTable NotAccelerated(const StageTable& software, const std::string& why);

}  // namespace covis::slam
