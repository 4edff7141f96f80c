#pragma once

#include <random>
#include <vector>

#include <Eigen/Geometry>

namespace covis::slam {

// Loop-closure candidates are keyframes SAMPLED from the older keyframes whose estimated pose could see what the
// current frame sees; there is no appearance-based place recognition. A loop is found when the drift so far keeps
// the current pose estimate within `radius` of the revisited keyframe.
struct LoopCandidateOptions {
  int count = 3;               // keyframes tested per search
  // Kinect-class views (57 x 43 degrees) of a room overlap when their centres are within about a metre and their
  // optical axes within 45 degrees.
  double radius = 1.0;         // metres between camera centres
  double max_angle_deg = 45;   // between optical axes
  void Check() const;
};

// Up to options.count distinct indices into keyframe_poses (world-from-camera), drawn uniformly from the keyframes
// before the last `exclude_latest` that lie within the radius and angle of `pose`.
std::vector<int> SampleLoopCandidates(const std::vector<Eigen::Isometry3d>& keyframe_poses, int exclude_latest,
                                      const Eigen::Isometry3d& pose, const LoopCandidateOptions& options, std::mt19937_64& rng);

}  // namespace covis::slam
