#include "sw/sfm/stage_timing.h"

namespace covis::sfm {

const char* StageName(Stage stage) {
  switch (stage) {
    case Stage::kDetection: return "detection";
    case Stage::kMatching: return "matching";
    case Stage::kSelection: return "selection";
    case Stage::kEssential: return "fundamental/essential";
    case Stage::kTriangulation: return "triangulation";
    case Stage::kPnp: return "pnp_ransac";
    case Stage::kEgoMotion: return "ego_motion";
    case Stage::kBundleAdjustment: return "bundle_adjustment";
    case Stage::kCount: break;
  }
  return "?";
}

std::vector<StageRecord> StageTimer::Table() const {
  std::vector<StageRecord> out;
  for (int i = 0; i < kStageCount; ++i) {
    out.push_back({StageName(static_cast<Stage>(i)), TimeKind::kHostCpu, frames_ ? sums_[i] / frames_ : 0.0, ""});
  }
  return out;
}

StageTable StageTimer::HostTable(const std::string& path) const {
  return StageTable{path, Table(), TimeKind::kHostCpu, MeanTotal(), frames(), MeanWall()};
}

StageTable AcceleratedPlaceholder(const StageTable& software, const std::string& why) {
  StageTable acc = PlaceKernelStages(software, {{StageName(Stage::kDetection), {}, why}, {StageName(Stage::kMatching), {}, why}});
  acc.path = "accelerated";
  acc.wall_seconds = 0;
  return acc;
}

StageTable AcceleratedTable(const StageTimer& timer, const std::string& detection_why, const std::string& matching_why) {
  return PlaceKernelStages(timer.HostTable("accelerated"),
                           {{StageName(Stage::kDetection), timer.accel(Stage::kDetection), detection_why},
                            {StageName(Stage::kMatching), timer.accel(Stage::kMatching), matching_why}});
}

}  // namespace covis::sfm
