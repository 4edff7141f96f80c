#pragma once

#include <ceres/sized_cost_function.h>

namespace covis::sfm {

// Pinhole reprojection residual of one observation, weighted by 1 / sigma of its pyramid level, with an analytic
// Jacobian. Parameters: a pose block of PoseManifold (R row-major, t) and a 3-D point. Autodiff through
// angle-axis cost most of the bundle adjustment's Jacobian time; here the Jacobian is a few multiply-adds.
class ReprojectionCost final : public ceres::SizedCostFunction<2, 12, 3> {
 public:
  struct Intrinsics {
    double fx, fy, cx, cy;
  };
  ReprojectionCost(double u, double v, const Intrinsics& k, double inv_sigma) : u_(u), v_(v), k_(k), inv_sigma_(inv_sigma) {}

  bool Evaluate(const double* const* parameters, double* residuals, double** jacobians) const override {
    const double* R = parameters[0];
    const double* t = parameters[0] + 9;
    const double* X = parameters[1];
    const double x = R[0] * X[0] + R[1] * X[1] + R[2] * X[2] + t[0];
    const double y = R[3] * X[0] + R[4] * X[1] + R[5] * X[2] + t[1];
    double z = R[6] * X[0] + R[7] * X[1] + R[8] * X[2] + t[2];
    // A point that crossed the camera keeps a finite residual; with its depth clamped, depth has no derivative.
    const bool clamped = z <= kMinDepth;
    if (clamped) z = kMinDepth;
    const double iz = 1.0 / z;
    residuals[0] = (k_.fx * x * iz + k_.cx - u_) * inv_sigma_;
    residuals[1] = (k_.fy * y * iz + k_.cy - v_) * inv_sigma_;
    if (jacobians == nullptr) return true;
    // d residual / d camera point (2x3).
    const double a00 = k_.fx * iz * inv_sigma_, a11 = k_.fy * iz * inv_sigma_;
    const double a02 = clamped ? 0.0 : -a00 * x * iz, a12 = clamped ? 0.0 : -a11 * y * iz;
    if (jacobians[0] != nullptr) {
      double* J = jacobians[0];  // 2 x 12 row-major: dp_i/dR_ij = X_j, dp/dt = I
      for (int j = 0; j < 3; ++j) {
        J[j] = a00 * X[j];
        J[3 + j] = 0;
        J[6 + j] = a02 * X[j];
        J[12 + j] = 0;
        J[12 + 3 + j] = a11 * X[j];
        J[12 + 6 + j] = a12 * X[j];
      }
      J[9] = a00, J[10] = 0, J[11] = a02;
      J[21] = 0, J[22] = a11, J[23] = a12;
    }
    if (jacobians[1] != nullptr) {
      double* J = jacobians[1];  // 2 x 3: A * R
      for (int j = 0; j < 3; ++j) {
        J[j] = a00 * R[j] + a02 * R[6 + j];
        J[3 + j] = a11 * R[3 + j] + a12 * R[6 + j];
      }
    }
    return true;
  }

 private:
  static constexpr double kMinDepth = 1e-6;
  double u_, v_;
  Intrinsics k_;
  double inv_sigma_;
};

}  // namespace covis::sfm
