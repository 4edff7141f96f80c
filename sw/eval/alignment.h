#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace covis::eval {

enum class AlignmentKind { kSe3, kSim3 };

// x_ref ≈ scale * rotation * x_est + translation.
struct Similarity {
  double scale = 1.0;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d Apply(const Eigen::Vector3d& x) const { return scale * rotation * x + translation; }
};

// Least-squares alignment of the columns of `est` onto `ref` (3xN each, N >= 3): Horn / SVD without scale for
// kSe3 (the TUM ATE definition), Umeyama with scale for kSim3 (monocular). Throws InputError for N < 3 or a
// degenerate (collinear) point set under kSim3.
Similarity Align(const Eigen::Matrix3Xd& est, const Eigen::Matrix3Xd& ref, AlignmentKind kind);

}  // namespace covis::eval
