#include "sw/eval/metrics.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"

namespace covis::eval {
namespace {

// ../shared/data/README.md, "Conformance numbers for trajectory evaluation".
struct Conformance {
  const char* sequence;
  int pairs;
  double ate, rpe_trans, rpe_rot;
};
void PrintTo(const Conformance& c, std::ostream* os) { *os << "fr1/" << c.sequence; }
constexpr Conformance kTable[] = {
    {"360", 745, 0.0708, 0.0930, 3.415},   {"desk", 574, 0.0258, 0.0332, 1.599},
    {"desk2", 606, 0.0426, 0.0521, 2.623}, {"floor", 1193, 0.0352, 0.0195, 1.189},
    {"plant", 1107, 0.0614, 0.0613, 3.053}, {"room", 1332, 0.1012, 0.0964, 3.157},
    {"rpy", 683, 0.0287, 0.0460, 2.736},   {"teddy", 1394, 0.1107, 0.0888, 5.006},
    {"xyz", 786, 0.0135, 0.0216, 0.934},
};

// Rounded to the printed number of decimals, the value must equal the printed one.
void ExpectPrinted(double value, double printed, int decimals, const std::string& what) {
  const double f = std::pow(10.0, decimals);
  EXPECT_EQ(std::llround(value * f), std::llround(printed * f)) << what << ": " << value << " vs " << printed;
}

class TumConformance : public ::testing::TestWithParam<Conformance> {};

TEST_P(TumConformance, ReproducesPublishedNumbers) {
  const Conformance& c = GetParam();
  const auto gt = FindDataFile(std::string("tum-eval/gt_fr1_") + c.sequence + ".txt");
  const auto est = FindDataFile(std::string("tum-eval/rgbdslam_fr1_") + c.sequence + ".txt");
  if (!gt || !est) GTEST_SKIP() << "tum-eval data not found under " << DataDir();
  const Trajectory ref = ReadTum(*gt), e = ReadTum(*est);
  const AteResult ate = ComputeAte(e, ref);
  EXPECT_EQ(ate.pairs, c.pairs);
  ExpectPrinted(ate.translation.rmse, c.ate, 4, std::string("ATE ") + c.sequence);
  const RpeResult rpe = ComputeRpe(e, ref);
  ExpectPrinted(rpe.translation.rmse, c.rpe_trans, 4, std::string("RPE trans ") + c.sequence);
  ExpectPrinted(rpe.rotation.rmse, c.rpe_rot, 3, std::string("RPE rot ") + c.sequence);
}

INSTANTIATE_TEST_SUITE_P(Fr1, TumConformance, ::testing::ValuesIn(kTable),
                         [](const auto& info) { return std::string(info.param.sequence); });

Trajectory Synthetic(int n) {
  Trajectory t(n);
  for (int i = 0; i < n; ++i) {
    t[i].stamp = 0.1 * i;
    t[i].pose = Eigen::Translation3d(std::sin(0.2 * i), 0.1 * i, std::cos(0.1 * i)) *
                Eigen::AngleAxisd(0.05 * i, Eigen::Vector3d::UnitY());
  }
  return t;
}

TEST(Metrics, Sim3RecoversAScaledRotatedCopyExactly) {
  const Trajectory ref = Synthetic(50);
  Trajectory est = ref;
  const Eigen::Isometry3d g = Eigen::Translation3d(3, -1, 2) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized());
  for (auto& p : est) {
    p.pose = g * p.pose;
    p.pose.translation() *= 0.25;
  }
  AteOptions sim3;
  sim3.align = AlignmentKind::kSim3;
  const AteResult a = ComputeAte(est, ref, sim3);
  EXPECT_EQ(a.pairs, 50);
  EXPECT_LT(a.translation.rmse, 1e-9);
  EXPECT_NEAR(a.alignment.scale, 4.0, 1e-9);
  // Without scale the same copy cannot align.
  EXPECT_GT(ComputeAte(est, ref).translation.rmse, 0.1);
}

TEST(Metrics, RpeIsZeroForRigidlyMovedCopyAndSeesAPerturbation) {
  const Trajectory ref = Synthetic(60);
  Trajectory est = ref;
  const Eigen::Isometry3d g = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitZ());
  for (auto& p : est) p.pose = g * p.pose;
  EXPECT_LT(ComputeRpe(est, ref).translation.rmse, 1e-9);
  // A 0.1 m jump between frames 30 and 31 appears in every pair that spans it (10 of the 1 s pairs).
  for (int i = 31; i < 60; ++i) est[i].pose.translation() += g.linear() * Eigen::Vector3d(0.1, 0, 0);
  const RpeResult r = ComputeRpe(est, ref);
  EXPECT_NEAR(r.translation.max, 0.1, 1e-9);
  EXPECT_LT(r.rotation.max, 1e-4);  // acos near 1 resolves ~1e-6 deg
}

TEST(Metrics, AssociationIsGreedySmallestFirstAndOneToOne) {
  Trajectory a(2), b(2);
  a[0].stamp = 1.000; a[1].stamp = 1.015;
  b[0].stamp = 1.010; b[1].stamp = 1.030;
  // 1.015-1.010 = 0.005 is the smallest: a1-b0; then a0 can only take b1 (0.03, too far) -> one pair.
  const Association pairs = Associate(a, b, 0.02);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], std::make_pair(1, 0));
}

TEST(Metrics, RefusesTrajectoriesThatDoNotOverlap) {
  Trajectory a = Synthetic(10), b = Synthetic(10);
  for (auto& p : b) p.stamp += 100;
  EXPECT_THROW(ComputeAte(a, b), InputError);
  EXPECT_THROW(ComputeRpe(a, b), InputError);
  RpeOptions bad;
  bad.delta = -1;
  EXPECT_THROW(ComputeRpe(a, a, bad), InputError);
}

}  // namespace
}  // namespace covis::eval
