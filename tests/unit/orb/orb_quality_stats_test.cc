#include "sw/orb/orb_quality_stats.h"

#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(OrbQualityStatsTest, MedianOddEvenEmptyAndInfinite) {
  EXPECT_EQ(MedianOf({3, 1, 2}), 2);
  EXPECT_EQ(MedianOf({4, 1, 3, 2}), 2.5);
  EXPECT_EQ(MedianOf({}), kInf);
  EXPECT_EQ(MedianOf({1, kInf, kInf, kInf}), kInf);
  EXPECT_EQ(MedianOf({1, 2, kInf, kInf}), kInf);  // (2 + inf) / 2
  EXPECT_EQ(MedianOf({1, 2, 3, kInf}), 2.5);
}

// Hand-computed: d = 1, 2, 3, -4, 5 -> ranks 1..5, W+ = 11, mean 7.5, variance 5*6*11/24 = 13.75,
// z = (11 - 7.5 - 0.5) / sqrt(13.75).
TEST(OrbQualityStatsTest, WilcoxonSmallExample) {
  const std::vector<double> a = {11, 12, 13, 6, 15}, b = {10, 10, 10, 10, 10};
  const PairedComparison w = WilcoxonSignedRank(a, b);
  EXPECT_EQ(w.wilcoxon_n, 5);
  EXPECT_DOUBLE_EQ(w.wilcoxon_w_plus, 11);
  EXPECT_NEAR(w.wilcoxon_z, 3.0 / std::sqrt(13.75), 1e-12);
  EXPECT_NEAR(w.wilcoxon_p, std::erfc(w.wilcoxon_z / std::sqrt(2.0)), 1e-12);
  // Swapping the arms flips the sign only.
  const PairedComparison s = WilcoxonSignedRank(b, a);
  EXPECT_DOUBLE_EQ(s.wilcoxon_w_plus, 4);
  EXPECT_NEAR(s.wilcoxon_z, -w.wilcoxon_z, 1e-12);
}

// Ties: |d| = 1, 1, 2, 2, 2 (one zero difference dropped) -> ranks 1.5, 1.5, 4, 4, 4; tie term (8-2)+(27-3) = 30.
TEST(OrbQualityStatsTest, WilcoxonTiesAndZeros) {
  const std::vector<double> a = {1, 0, 3, 2, 7, 5}, b = {0, 1, 1, 2, 5, 3};
  const PairedComparison w = WilcoxonSignedRank(a, b);
  EXPECT_EQ(w.wilcoxon_n, 5);
  EXPECT_DOUBLE_EQ(w.wilcoxon_w_plus, 1.5 + 4 + 4 + 4);
  const double variance = 5.0 * 6 * 11 / 24 - 30.0 / 48;
  EXPECT_NEAR(w.wilcoxon_z, (13.5 - 7.5 - 0.5) / std::sqrt(variance), 1e-12);
}

TEST(OrbQualityStatsTest, FailedRunsRankAsTheLargestDifference) {
  const std::vector<double> a = {kInf, 1, 1, kInf}, b = {1, 2, 2, kInf};
  const PairedComparison w = WilcoxonSignedRank(a, b);
  EXPECT_EQ(w.wilcoxon_n, 3);  // inf vs inf is a tie
  EXPECT_DOUBLE_EQ(w.wilcoxon_w_plus, 3);
}

TEST(OrbQualityStatsTest, IdenticalAndScaledArms) {
  std::vector<double> b;
  std::mt19937 rng(3);
  std::exponential_distribution<double> e(10.0);
  for (int i = 0; i < 60; ++i) b.push_back(e(rng));
  BootstrapOptions o;
  o.resamples = 500;
  const PairedComparison same = ComparePaired(b, b, o);
  EXPECT_EQ(same.ratio, 1);
  EXPECT_EQ(same.ci_low, 1);
  EXPECT_EQ(same.ci_high, 1);
  EXPECT_EQ(same.ties, 60);
  EXPECT_EQ(same.wilcoxon_n, 0);
  EXPECT_EQ(same.wilcoxon_p, 1);
  std::vector<double> a = b;
  for (double& x : a) x *= 1.5;
  o.block = 5;
  const PairedComparison scaled = ComparePaired(a, b, o);
  EXPECT_NEAR(scaled.ratio, 1.5, 1e-12);
  EXPECT_NEAR(scaled.ci_low, 1.5, 1e-12);  // every resample keeps the pairing, so every ratio is 1.5
  EXPECT_NEAR(scaled.ci_high, 1.5, 1e-12);
  EXPECT_NEAR(scaled.median_item_ratio, 1.5, 1e-12);
  EXPECT_EQ(scaled.a_better, 0);
  EXPECT_GT(scaled.wilcoxon_z, 6);
  EXPECT_LT(scaled.wilcoxon_p, 1e-9);
}

// Two independent samples of one distribution: the interval must contain 1 in most repetitions and must be wide for
// 20 items and narrower for 300 (what the KITTI protocol relies on).
TEST(OrbQualityStatsTest, BootstrapIntervalCoversAndShrinks) {
  std::mt19937 rng(7);
  std::lognormal_distribution<double> d(-2.0, 0.8);
  BootstrapOptions o;
  o.resamples = 400;
  int covered = 0;
  double width20 = 0, width300 = 0;
  const int repetitions = 40;
  for (int r = 0; r < repetitions; ++r) {
    std::vector<double> a, b;
    for (int i = 0; i < 300; ++i) {
      a.push_back(d(rng));
      b.push_back(d(rng));
    }
    o.seed = static_cast<uint64_t>(r + 1);
    const PairedComparison all = ComparePaired(a, b, o);
    if (all.ci_low <= 1 && 1 <= all.ci_high) ++covered;
    width300 += all.ci_high - all.ci_low;
    a.resize(20);
    b.resize(20);
    const PairedComparison few = ComparePaired(a, b, o);
    width20 += few.ci_high - few.ci_low;
    EXPECT_LE(few.ci_low, few.ratio);
    EXPECT_GE(few.ci_high, few.ratio);
  }
  EXPECT_GE(covered, repetitions * 8 / 10);
  EXPECT_GT(width20, 2.5 * width300);
}

TEST(OrbQualityStatsTest, RejectsBadInput) {
  BootstrapOptions o;
  EXPECT_THROW(ComparePaired({1, 2}, {1, 2, 3}, o), InputError);
  EXPECT_THROW(ComparePaired({1}, {1}, o), InputError);
  EXPECT_THROW(ComparePaired({1, std::nan("")}, {1, 2}, o), InputError);
  o.block = 3;
  EXPECT_THROW(ComparePaired({1, 2}, {1, 2}, o), InputError);
  o.block = 0;
  EXPECT_THROW(o.Check(), InputError);
  o = BootstrapOptions{};
  o.resamples = 10;
  EXPECT_THROW(o.Check(), InputError);
  o = BootstrapOptions{};
  o.confidence = 1;
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
}  // namespace covis
