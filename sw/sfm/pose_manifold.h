#pragma once

#include <ceres/manifold.h>

namespace covis::sfm {

// A camera pose as one 12-double parameter block: the rotation matrix row-major (9) then the translation (3).
// The tangent space is (delta_rotation, delta_translation): Plus(R, t; w, d) = (exp([w]x) R, t + d).
// Keeping R as a matrix makes the reprojection Jacobian w.r.t. the ambient parameters linear in the point (no
// trigonometry per residual evaluation, unlike angle-axis), and the left perturbation keeps R on SO(3).
class PoseManifold final : public ceres::Manifold {
 public:
  static constexpr int kAmbientSize = 12;
  static constexpr int kTangentSize = 6;
  int AmbientSize() const override { return kAmbientSize; }
  int TangentSize() const override { return kTangentSize; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace covis::sfm
