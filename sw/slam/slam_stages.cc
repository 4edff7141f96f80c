#include "sw/slam/slam_stages.h"

#include <algorithm>

namespace covis::slam {

const char* StageName(Stage stage) {
  switch (stage) {
    case Stage::kDetection: return "detection";
    case Stage::kMatching: return "matching";
    case Stage::kLifting: return "3-D lifting";
    case Stage::kMotion: return "RANSAC motion";
    case Stage::kGraph: return "graph optimisation";
    case Stage::kMap: return "map insertion";
    case Stage::kCount: break;
  }
  return "?";
}

StageTable SoftwareTable(const StageTimer& timer) {
  StageTable t;
  t.path = "software";
  t.frames = timer.frames();
  const double n = std::max(1, timer.frames());
  for (int i = 0; i < kStageCount; ++i) {
    const auto stage = static_cast<Stage>(i);
    t.stages.push_back({StageName(stage), TimeKind::kHostCpu, timer.Sum(stage) / n, ""});
  }
  t.total_seconds = timer.TotalSum() / n;
  t.wall_seconds = timer.WallSum() / n;
  return t;
}

StageTable AcceleratedTable(const StageTimer& timer, const std::string& why) {
  StageTable t = PlaceKernelStages(SoftwareTable(timer),
                                   {{StageName(Stage::kDetection), timer.accel(Stage::kDetection), why},
                                    {StageName(Stage::kMatching), timer.accel(Stage::kMatching), why}});
  t.path = "accelerated";
  return t;
}

StageTable NotAccelerated(const StageTable& software, const std::string& why) {
  StageTable t = PlaceKernelStages(software, {{StageName(Stage::kDetection), {}, why}, {StageName(Stage::kMatching), {}, why}});
  t.path = "accelerated";
  t.wall_seconds = 0;
  return t;
}

}  // namespace covis::slam
