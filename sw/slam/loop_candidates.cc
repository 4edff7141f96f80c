#include "sw/slam/loop_candidates.h"

#include <algorithm>
#include <cmath>

#include "sw/core/error.h"

namespace covis::slam {

void LoopCandidateOptions::Check() const {
  if (count < 0) throw InputError("loop candidates: count must be >= 0");
  if (!(radius > 0)) throw InputError("loop candidates: radius must be positive");
  if (!(max_angle_deg > 0 && max_angle_deg <= 180)) throw InputError("loop candidates: max_angle_deg must be in (0, 180]");
}

std::vector<int> SampleLoopCandidates(const std::vector<Eigen::Isometry3d>& keyframe_poses, int exclude_latest,
                                      const Eigen::Isometry3d& pose, const LoopCandidateOptions& options, std::mt19937_64& rng) {
  const int older = static_cast<int>(keyframe_poses.size()) - std::max(0, exclude_latest);
  std::vector<int> near;
  const double min_cos = std::cos(options.max_angle_deg * M_PI / 180.0);
  const Eigen::Vector3d axis = pose.rotation().col(2);
  for (int k = 0; k < older; ++k) {
    const Eigen::Isometry3d& kf = keyframe_poses[static_cast<size_t>(k)];
    if ((kf.translation() - pose.translation()).norm() > options.radius) continue;
    if (kf.rotation().col(2).dot(axis) < min_cos) continue;
    near.push_back(k);
  }
  // Partial Fisher-Yates: the first `count` entries become a uniform sample without repetition.
  const int take = std::min(options.count, static_cast<int>(near.size()));
  for (int i = 0; i < take; ++i) {
    std::uniform_int_distribution<int> pick(i, static_cast<int>(near.size()) - 1);
    std::swap(near[static_cast<size_t>(i)], near[static_cast<size_t>(pick(rng))]);
  }
  near.resize(static_cast<size_t>(take));
  return near;
}

}  // namespace covis::slam
