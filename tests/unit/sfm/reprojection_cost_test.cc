#include "sw/sfm/reprojection_cost.h"

#include <array>
#include <cmath>

#include <ceres/numeric_diff_cost_function.h>
#include <gtest/gtest.h>

namespace covis::sfm {
namespace {

constexpr ReprojectionCost::Intrinsics kIntrinsics{718.856, 720.1, 607.19, 185.22};

// The same residual written plainly, differentiated numerically: the reference for the analytic Jacobian.
struct PlainResidual {
  bool operator()(const double* pose, const double* X, double* residual) const {
    double p[3];
    for (int i = 0; i < 3; ++i) p[i] = pose[3 * i] * X[0] + pose[3 * i + 1] * X[1] + pose[3 * i + 2] * X[2] + pose[9 + i];
    residual[0] = (kIntrinsics.fx * p[0] / p[2] + kIntrinsics.cx - u) * inv_sigma;
    residual[1] = (kIntrinsics.fy * p[1] / p[2] + kIntrinsics.cy - v) * inv_sigma;
    return true;
  }
  double u, v, inv_sigma;
};

std::array<double, 12> Pose() {
  // A rotation of 0.2 rad about (1, 2, 3)/|.| and a translation; any valid pose does.
  const double c = std::cos(0.2), s = std::sin(0.2), n = std::sqrt(14.0);
  const double x = 1 / n, y = 2 / n, z = 3 / n, C = 1 - c;
  return {c + x * x * C,     x * y * C - z * s, x * z * C + y * s,
          y * x * C + z * s, c + y * y * C,     y * z * C - x * s,
          z * x * C - y * s, z * y * C + x * s, c + z * z * C,
          0.4,               -0.3,              1.5};
}

TEST(ReprojectionCost, AnalyticJacobianMatchesNumericDifferentiation) {
  const double u = 640.5, v = 170.25, inv_sigma = 1 / 1.44;
  const ReprojectionCost analytic(u, v, kIntrinsics, inv_sigma);
  ceres::NumericDiffCostFunction<PlainResidual, ceres::CENTRAL, 2, 12, 3> numeric(new PlainResidual{u, v, inv_sigma});
  const std::array<double, 12> pose = Pose();
  const double X[3] = {2.0, -1.0, 12.0};
  const double* parameters[2] = {pose.data(), X};
  double ra[2], rn[2], ja_pose[24], ja_point[6], jn_pose[24], jn_point[6];
  double* ja[2] = {ja_pose, ja_point};
  double* jn[2] = {jn_pose, jn_point};
  ASSERT_TRUE(analytic.Evaluate(parameters, ra, ja));
  ASSERT_TRUE(numeric.Evaluate(parameters, rn, jn));
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(ra[i], rn[i], 1e-12);
  for (int i = 0; i < 24; ++i) EXPECT_NEAR(ja_pose[i], jn_pose[i], 1e-6 * (1 + std::abs(jn_pose[i]))) << "pose entry " << i;
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(ja_point[i], jn_point[i], 1e-6 * (1 + std::abs(jn_point[i]))) << "point entry " << i;
}

TEST(ReprojectionCost, PointBehindTheCameraStaysFiniteWithoutDepthDerivative) {
  const ReprojectionCost cost(300, 200, kIntrinsics, 1.0);
  const std::array<double, 12> identity = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const double X[3] = {1.0, 1.0, -5.0};
  const double* parameters[2] = {identity.data(), X};
  double r[2], j_pose[24], j_point[6];
  double* j[2] = {j_pose, j_point};
  ASSERT_TRUE(cost.Evaluate(parameters, r, j));
  EXPECT_TRUE(std::isfinite(r[0]) && std::isfinite(r[1]));
  for (double d : j_pose) EXPECT_TRUE(std::isfinite(d));
  EXPECT_EQ(j_point[2], 0.0);  // d residual / d depth with the depth clamped
  EXPECT_EQ(j_point[5], 0.0);
}

TEST(ReprojectionCost, ResidualIsTheWeightedPixelError) {
  const std::array<double, 12> identity = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  const double X[3] = {1.0, 0.5, 10.0};
  const double u = kIntrinsics.fx * 0.1 + kIntrinsics.cx, v = kIntrinsics.fy * 0.05 + kIntrinsics.cy;
  const ReprojectionCost cost(u + 3, v - 4, kIntrinsics, 0.5);
  const double* parameters[2] = {identity.data(), X};
  double r[2];
  ASSERT_TRUE(cost.Evaluate(parameters, r, nullptr));
  EXPECT_NEAR(r[0], -1.5, 1e-9);
  EXPECT_NEAR(r[1], 2.0, 1e-9);
}

}  // namespace
}  // namespace covis::sfm
