#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace covis::slam {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Perturbations of a rigid motion T are taken on the left, T' = exp(delta) T with delta = (rotation vector,
// translation), everywhere in the module: in the refinement's information matrix, the pose-graph residual and the
// edges' information matrices.
Eigen::Isometry3d ExpSe3(const Vector6d& delta);
Vector6d LogSe3(const Eigen::Isometry3d& t);

struct RigidRefinementOptions {
  int iterations = 10;
  double convergence = 1e-9;  // stop when the squared update norm falls below this
  void Check() const;
};

struct RefinedMotion {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  // Inverse covariance of `transform` in the left-perturbation tangent (rotation first), from the points' noise
  // models, inflated by the a-posteriori variance factor when the residuals are larger than the models allow.
  Matrix6d information = Matrix6d::Zero();
  double chi2 = 0;              // sum of squared Mahalanobis residuals at the solution
  double variance_factor = 1;   // chi2 / (3n - 6), at least 1
  int iterations = 0;
};

// Maximum-likelihood rigid motion target ≈ T * source under anisotropic point noise: Gauss-Newton on
// sum_i r_i^T (R S_i R^T + T_i)^-1 r_i, r_i = R s_i + t - t_i, over the listed correspondences, from `initial`.
// The lateral noise of a lifted keypoint is a few pixels' worth while its axial noise grows with z^2, so this
// weights each point along its own ray instead of treating the three axes alike as Horn's closed form does.
RefinedMotion RefineRigidMotion(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Matrix3d>& source_cov,
                                const std::vector<Eigen::Vector3d>& target, const std::vector<Eigen::Matrix3d>& target_cov,
                                const std::vector<int>& indices, const Eigen::Isometry3d& initial,
                                const RigidRefinementOptions& options);

}  // namespace covis::slam
