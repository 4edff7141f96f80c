#include "sw/geometry/two_view.h"

#include "sw/core/error.h"

#include <cmath>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace covis::geometry {
namespace {

struct Scene {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
  std::vector<Eigen::Vector3d> X;
  std::vector<Eigen::Vector2d> x0, x1;
};

// Points 4-12 m in front of camera 0; camera 1 moved by `baseline` (metres) and rotated 5 degrees.
Scene MakeScene(double baseline, double noise_px, double focal, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), depth(4, 12);
  std::normal_distribution<double> noise(0, noise_px / focal);
  Scene s;
  s.R = Eigen::AngleAxisd(5 * M_PI / 180, Eigen::Vector3d(0.2, 1, 0.1).normalized()).toRotationMatrix();
  s.t = Eigen::Vector3d(baseline, 0.1 * baseline, 0.3 * baseline);
  // One draw per statement: the order in which function arguments are evaluated is unspecified (GCC takes them
  // right to left on x86-64, left to right on armhf), and the scene must be the same on every machine. y before x
  // is the x86-64 order.
  auto pair = [&rng](auto& dist) {
    const double second = dist(rng);
    const double first = dist(rng);
    return Eigen::Vector2d(first, second);
  };
  for (int i = 0; i < n; ++i) {
    const double z = depth(rng);
    const Eigen::Vector2d xy = pair(u);
    const Eigen::Vector3d X(xy.x() * 0.5 * z, xy.y() * 0.4 * z, z);
    const Eigen::Vector3d c1 = s.R * X + s.t;
    if (c1.z() <= 0.5) continue;
    s.X.push_back(X);
    s.x0.push_back(X.hnormalized() + pair(noise));
    s.x1.push_back(c1.hnormalized() + pair(noise));
  }
  return s;
}

class TwoViewMethods : public ::testing::TestWithParam<EssentialMethod> {};

TEST_P(TwoViewMethods, RecoversMotionAndStructure) {
  const Scene s = MakeScene(1.0, 0.5, 700, 300, 7);
  TwoViewOptions o;
  o.essential = GetParam();
  const TwoViewResult r = EstimateTwoView(s.x0, s.x1, 700, o);
  ASSERT_EQ(r.status, TwoViewStatus::kOk) << ToString(r.status);
  EXPECT_LT(Eigen::AngleAxisd(r.R.transpose() * s.R).angle() * 180 / M_PI, 0.5);
  EXPECT_GT(r.t.dot(s.t.normalized()), 0.995);
  EXPECT_GT(r.inliers, 200);  // of ~300, at 0.5 px noise and a 1 px RANSAC threshold
  EXPECT_GT(r.rotation_free_flow_px, o.min_rotation_free_flow_px);
  EXPECT_GT(r.flow_to_parallax, o.min_flow_to_parallax);
  // Structure up to the unit-baseline scale.
  const double scale = s.t.norm();
  int close = 0;
  for (size_t i = 0; i < s.X.size(); ++i) close += r.inlier[i] && (r.points[i] * scale - s.X[i]).norm() < 0.05 * s.X[i].z();
  EXPECT_GT(close, 150);
}

INSTANTIATE_TEST_SUITE_P(Essential, TwoViewMethods, ::testing::Values(EssentialMethod::kFivePoint, EssentialMethod::kFromFundamental));

TEST(TwoView, FlagsSmallBaselineAndDegenerateInput) {
  TwoViewOptions o;
  const Scene tiny = MakeScene(0.01, 0.3, 700, 300, 3);
  // 1 cm of baseline: either flagged as too small or E itself is ill-conditioned; never accepted.
  const TwoViewStatus tiny_status = EstimateTwoView(tiny.x0, tiny.x1, 700, o).status;
  EXPECT_TRUE(tiny_status == TwoViewStatus::kSmallBaseline || tiny_status == TwoViewStatus::kDegenerate) << ToString(tiny_status);
  // Unrelated correspondences: no essential matrix explains them.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<Eigen::Vector2d> a, b;
  for (int i = 0; i < 300; ++i) {
    a.emplace_back(u(rng), u(rng));
    b.emplace_back(u(rng), u(rng));
  }
  EXPECT_EQ(EstimateTwoView(a, b, 700, o).status, TwoViewStatus::kDegenerate);
  a.resize(10);
  b.resize(10);
  EXPECT_EQ(EstimateTwoView(a, b, 700, o).status, TwoViewStatus::kTooFewMatches);
}

// A car creeping forward past a distant scene (KITTI 07's first frames): 5 cm of baseline, every point 80-240
// baselines away. E fits almost all pairs, but cheirality has no point near enough to decide on: that is "wait for
// more baseline", not a degenerate pair whose reference frame should be dropped (which would keep the baseline from
// ever growing).
TEST(TwoView, DistantSceneAtTinyBaselineIsSmallBaselineNotDegenerate) {
  TwoViewOptions o;
  const Scene s = MakeScene(0.05, 0.3, 700, 300, 9);
  const TwoViewResult r = EstimateTwoView(s.x0, s.x1, 700, o);
  EXPECT_EQ(r.status, TwoViewStatus::kSmallBaseline) << ToString(r.status);
  EXPECT_GE(r.essential_inliers, o.min_inliers);
}

// A pure rotation with matching noise: whatever E the RANSAC fits to the noise, the rays move by no more than the
// noise once the best rotation is taken out, so the pair must wait for baseline -- it must not be accepted.
TEST(TwoView, PureRotationIsNeverAnInitialisation) {
  TwoViewOptions o;
  o.min_median_parallax_deg = 0;  // leave only the model-free test to decide
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Scene s = MakeScene(0.0, 0.7, 700, 300, seed);
    const TwoViewResult r = EstimateTwoView(s.x0, s.x1, 700, o);
    EXPECT_NE(r.status, TwoViewStatus::kOk) << "seed " << seed;
    if (r.essential_inliers > 0) {
      EXPECT_LT(r.rotation_free_flow_px, 1.5) << "seed " << seed;
    }
  }
  // The same scene with 1 m of baseline: several pixels of flow no rotation explains.
  const Scene moved = MakeScene(1.0, 0.7, 700, 300, 1);
  const TwoViewResult r = EstimateTwoView(moved.x0, moved.x1, 700, o);
  EXPECT_EQ(r.status, TwoViewStatus::kOk) << ToString(r.status);
  EXPECT_GT(r.rotation_free_flow_px, 5.0);
}

// The values of KITTI 07's wrong initialisation (frames 0-3 at 1650 features): parallax and flow each pass their
// own test; only their disagreement shows the E solution put a rotation error into its translation.
TEST(TwoView, ParallaxTheFlowDoesNotShowIsSmallBaseline) {
  TwoViewOptions o;
  TwoViewResult r;
  r.ranked_parallax_deg = 3.56;
  r.median_parallax_deg = 3.13;
  r.rotation_free_flow_px = 2.23;
  r.flow_to_parallax = 2.23 / (std::tan(3.13 * M_PI / 180) * 718.856);
  EXPECT_EQ(BaselineStatus(r, o), TwoViewStatus::kSmallBaseline);
  // The accepted pair of the same sequence at 2000 features (frames 0-5).
  r.ranked_parallax_deg = 1.22;
  r.median_parallax_deg = 0.756;
  r.rotation_free_flow_px = 2.92;
  r.flow_to_parallax = 2.92 / (std::tan(0.756 * M_PI / 180) * 718.856);
  EXPECT_EQ(BaselineStatus(r, o), TwoViewStatus::kOk);
}

// Sideways motion past a shallow scene: the rotation fit absorbs most of the flow, yet a correct E keeps a ratio of
// flow to parallax well above the threshold (7-Scenes measured 0.16-0.19).
TEST(TwoView, SidewaysMotionKeepsEnoughRotationFreeFlow) {
  TwoViewOptions o;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Scene s = MakeScene(0.3, 0.5, 700, 300, seed);
    const TwoViewResult r = EstimateTwoView(s.x0, s.x1, 700, o);
    EXPECT_EQ(r.status, TwoViewStatus::kOk) << "seed " << seed << " " << ToString(r.status) << " ratio " << r.flow_to_parallax;
    EXPECT_GT(r.flow_to_parallax, o.min_flow_to_parallax) << "seed " << seed;
  }
}

TEST(TwoView, OptionsAreChecked) {
  TwoViewOptions o;
  o.min_rotation_free_flow_px = -1;
  EXPECT_THROW(o.Check(), InputError);
  o = TwoViewOptions();
  o.min_flow_to_parallax = -0.1;
  EXPECT_THROW(o.Check(), InputError);
}

TEST(Triangulation, BothMethodsAreExactWithoutNoise) {
  const Scene s = MakeScene(1.0, 0.0, 700, 100, 11);
  Eigen::Matrix<double, 3, 4> P0 = Eigen::Matrix<double, 3, 4>::Zero(), P1;
  P0.leftCols<3>().setIdentity();
  P1 << s.R, s.t;
  for (TriangulationMethod m : {TriangulationMethod::kLinear, TriangulationMethod::kOptimal}) {
    const auto X = Triangulate(P0, P1, s.x0, s.x1, m);
    for (size_t i = 0; i < X.size(); ++i) EXPECT_LT((X[i] - s.X[i]).norm(), 1e-6 * s.X[i].norm());
  }
  // The essential matrix of the two poses satisfies the epipolar constraint.
  const Eigen::Matrix3d E = EssentialFromPoses(P0, P1);
  for (size_t i = 0; i < s.x0.size(); ++i) EXPECT_NEAR(s.x1[i].homogeneous().dot(E * s.x0[i].homogeneous()), 0, 1e-9);
}

}  // namespace
}  // namespace covis::geometry
