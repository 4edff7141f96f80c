#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "sw/core/accel_stats.h"
#include "sw/sfm/stage_timing.h"

namespace covis::slam {

// The per-stage table of `covis slam`. Its time kinds, accelerated-call sums and file layout (stages.csv columns,
// stages.json shape) are those of `covis sfm` (sw/sfm/stage_timing.h); the stages are the RGB-D pipeline's.
enum class Stage { kDetection, kMatching, kLifting, kMotion, kGraph, kMap, kCount };
inline constexpr int kStageCount = static_cast<int>(Stage::kCount);
const char* StageName(Stage stage);

using sfm::TimeKind;

class StageTimer {
 public:
  void Add(Stage stage, double seconds) { sums_[static_cast<int>(stage)] += seconds; }
  // One call of the stage's kernel: where it ran (`stats`) and its host CPU time.
  void AddAccel(Stage stage, const AccelRunStats& stats, double host_seconds);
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
  const sfm::AccelStageSums& accel(Stage stage) const { return accel_[static_cast<int>(stage)]; }

 private:
  std::array<double, kStageCount> sums_{};
  std::array<sfm::AccelStageSums, kStageCount> accel_{};
  double total_ = 0, wall_ = 0;
  int frames_ = 0;
};

struct StageRow {
  Stage stage;
  TimeKind kind = TimeKind::kHostCpu;
  double mean_seconds = 0;  // per frame
  std::string note;
};

struct StageTable {
  std::string path;  // "software" / "accelerated"
  std::vector<StageRow> rows;
  TimeKind total_kind = TimeKind::kHostCpu;
  double total_seconds = 0;  // per frame
  double wall_seconds = 0;   // per frame, elapsed
  int frames = 0;
};

// Host CPU means per frame (graph optimisation and map insertion run once at the end; they are spread over the
// frames like everything else).
StageTable SoftwareTable(const StageTimer& timer);
// Detection and matching in fabric time when their calls ran on the twin (board: host time of the calls), the other
// stages in host CPU time of the same run; a kernel stage that ran on software is n/a with `why`.
StageTable AcceleratedTable(const StageTimer& timer, const std::string& why);
// The accelerated column of a software-only run: detection and matching n/a.
StageTable NotAccelerated(const StageTable& software, const std::string& why);

std::string FormatStageTables(const std::vector<StageTable>& tables);
void WriteStagesCsv(const std::filesystem::path& path, const std::vector<StageTable>& tables);
void WriteStagesJson(const std::filesystem::path& path, const std::vector<StageTable>& tables, const std::string& extra_json);

}  // namespace covis::slam
