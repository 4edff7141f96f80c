#pragma once

#include <array>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

#include "sw/core/accel_stats.h"
#include "sw/core/cpu_clock.h"

namespace covis::sfm {

// The per-stage table of the CubeSat reference system.
enum class Stage { kDetection, kMatching, kSelection, kEssential, kTriangulation, kPnp, kEgoMotion, kBundleAdjustment, kCount };
inline constexpr int kStageCount = static_cast<int>(Stage::kCount);
const char* StageName(Stage stage);

// Where a number comes from: measured host CPU (wall) time, simulated fabric time from the Verilator twin at a
// stated clock, or a projection. "n/a" = the path has no implementation of the stage (no accelerator).
// kMixed: a total that adds fabric time of the accelerated stages to host time of the others.
enum class TimeKind { kHostCpu, kFabricSim, kProjection, kNotAvailable, kMixed };
const char* TimeKindName(TimeKind kind);

struct StageRecord {
  Stage stage;
  TimeKind kind = TimeKind::kHostCpu;
  double mean_seconds = 0;  // mean per frame over `frames`
  std::string note;         // e.g. "150 MHz" for fabric-sim, "no accelerator"
};

// Where the accelerated calls of one stage ran, summed over a run.
struct AccelStageSums {
  double fabric_seconds = 0;  // twin: cycles / clock
  double clock_hz = 0;
  int fabric_calls = 0;       // calls that ran on the twin with cycle counts
  int board_calls = 0;        // calls that ran on the board (no cycle counter: host time of the call)
  double board_seconds = 0;
  int software_calls = 0;     // calls of the stage's kernel that ran on software
};

// Accumulates per-frame stage times; Table() turns them into per-frame means.
class StageTimer {
 public:
  void Add(Stage stage, double seconds) { sums_[static_cast<int>(stage)] += seconds; }
  // One call of the stage's kernel: `stats` says where it ran; `host_seconds` is its host CPU time.
  void AddAccel(Stage stage, const AccelRunStats& stats, double host_seconds);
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

 private:
  std::array<double, kStageCount> sums_{};
  std::array<AccelStageSums, kStageCount> accel_{};
  double total_ = 0, wall_ = 0;
  int frames_ = 0;
};

// One run path (software or accelerated) of the table.
struct StageTable {
  std::string path;  // "software" / "accelerated"
  std::vector<StageRecord> stages;
  TimeKind total_kind = TimeKind::kHostCpu;
  double total_seconds = 0;
  int frames = 0;
  double wall_seconds = 0;  // mean elapsed time per frame (0 = not measured)
};

// The accelerated path of a run whose front end has no accelerator: detection and matching are "n/a (no
// accelerator)", the ARM-side stages are the software path's host times.
StageTable AcceleratedPlaceholder(const StageTable& software, const std::string& why = "no accelerator");

// The accelerated path of a run made with an accelerated front end: detection and matching in fabric time from the
// twin (board: host time of the calls), the ARM-side stages in host CPU time of the same run. A kernel stage whose
// calls all ran on software is n/a with `why[stage]` (e.g. "ORB accelerator not available: ...").
StageTable AcceleratedTable(const StageTimer& timer, const std::string& detection_why, const std::string& matching_why);

// software / accelerated for one stage, 0 when either is not a number.
double SpeedUp(const StageRecord& software, const StageRecord& accelerated);

void WriteStagesCsv(const std::filesystem::path& path, const std::vector<StageTable>& tables);
void WriteStagesJson(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& extra_json);
// Horizontal bar chart (ms per frame per stage, one bar per path), drawn with OpenCV.
void DrawStagesChart(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& title);
std::string FormatStagesTable(const std::vector<StageTable>& tables);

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
