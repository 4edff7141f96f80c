#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace covis::slam {

struct RigidRansacOptions {
  // A correspondence is an inlier when the moved source point lies within this distance of its target: 3 cm, the
  // threshold of Endres et al., about 3 sigma of the depth noise of a point pair at 2.5 m.
  double inlier_threshold = 0.03;
  int max_iterations = 1000;
  double confidence = 0.999;  // stop once a better sample is this unlikely
  int min_inliers = 20;       // fewer cannot tell a true motion from a chance agreement of 3-point samples
  // The sample's three points must span a triangle whose shortest side is at least this long, so that the noise of
  // one point cannot swing the rotation.
  double min_sample_side = 0.05;
  uint64_t seed = 1;          // the sampler is deterministic: one input, one result
  void Check() const;
};

struct RigidEstimate {
  bool valid = false;
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();  // target ≈ transform * source
  std::vector<int> inliers;                                      // indices into the correspondences
  int iterations = 0;
};

// RANSAC over 3-point samples (Horn's closed form, eval::Align without scale), then the inlier set refined with the
// same closed form on all inliers until it stops changing. Valid when at least min_inliers agree.
RigidEstimate EstimateRigidRansac(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                                  const RigidRansacOptions& options);

// The closed-form rigid motion (Horn / Umeyama without scale) of the listed correspondences, and the inliers of a
// motion under a threshold.
Eigen::Isometry3d AlignRigid(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                             const std::vector<int>& indices);
std::vector<int> RigidInliers(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                              const Eigen::Isometry3d& transform, double threshold);

}  // namespace covis::slam
