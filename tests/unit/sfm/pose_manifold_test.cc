#include "sw/sfm/pose_manifold.h"

#include <Eigen/Geometry>
#include <ceres/manifold_test_utils.h>
#include <gtest/gtest.h>

namespace covis::sfm {
namespace {

using Ambient = Eigen::Matrix<double, PoseManifold::kAmbientSize, 1>;
using Tangent = Eigen::Matrix<double, PoseManifold::kTangentSize, 1>;

Ambient Block(const Eigen::Vector3d& axis_angle, const Eigen::Vector3d& t) {
  const double angle = axis_angle.norm();
  const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis_angle / angle).toRotationMatrix();
  Ambient x;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) x(3 * r + c) = R(r, c);
    x(9 + r) = t(r);
  }
  return x;
}

TEST(PoseManifold, SatisfiesCeresManifoldInvariants) {
  const PoseManifold manifold;
  const Ambient x = Block({0.3, -0.2, 0.9}, {1.0, -2.0, 0.5});
  const Ambient y = Block({-0.1, 0.4, 0.2}, {0.2, 0.3, -1.0});
  Tangent delta;
  delta << 0.05, -0.02, 0.1, 0.3, -0.1, 0.2;
  using namespace ceres;  // the macro names ceres' matchers and its Vector unqualified
  EXPECT_THAT_MANIFOLD_INVARIANTS_HOLD(manifold, Vector(x), Vector(delta), Vector(y), 1e-9);
}

TEST(PoseManifold, PlusIsALeftRotationAndATranslationStep) {
  const PoseManifold manifold;
  const Ambient x = Block({0.3, -0.2, 0.9}, {1.0, -2.0, 0.5});
  Tangent delta;
  delta << 0, 0, 0.5, 1, 2, 3;
  Ambient y;
  manifold.Plus(x.data(), delta.data(), y.data());
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> Rx(x.data()), Ry(y.data());
  EXPECT_LT((Ry - Rz * Rx).norm(), 1e-12);
  EXPECT_LT((Ry * Ry.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(y(9), 2.0);
  EXPECT_DOUBLE_EQ(y(10), 0.0);
  EXPECT_DOUBLE_EQ(y(11), 3.5);
}

}  // namespace
}  // namespace covis::sfm
