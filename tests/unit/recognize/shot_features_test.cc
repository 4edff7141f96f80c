#include "sw/recognize/shot_features.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"

namespace covis {
namespace {

TEST(ShotFeatures, OptionsCheckRejectsBadValues) {
  ShotOptions o;
  EXPECT_NO_THROW(o.Check());
  o.sampling_radius = 0;
  EXPECT_THROW(o.Check(), InputError);
  o = ShotOptions{};
  o.shot_radius = -1;
  EXPECT_THROW(o.Check(), InputError);
  o = ShotOptions{};
  o.normal_k = 1;
  EXPECT_THROW(o.Check(), InputError);
  o = ShotOptions{};
  o.threads = -2;
  EXPECT_THROW(o.Check(), InputError);
}

// A noisy hemisphere sampled densely: every keypoint far from the rim has a full SHOT support, so its descriptor is
// finite and, as PCL normalises SHOT, of unit L2 norm.
TEST(ShotFeatures, SyntheticHemisphereGivesUnitNormDescriptors) {
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.f, 0.0005f);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 120; ++i)
    for (int j = 0; j < 120; ++j) {
      const float th = 3.14159265f * 0.5f * i / 119.f, ph = 2 * 3.14159265f * j / 120.f;
      points.emplace_back(0.1f * std::sin(th) * std::cos(ph) + noise(rng), 0.1f * std::sin(th) * std::sin(ph) + noise(rng),
                          0.1f * std::cos(th) + noise(rng));
    }
  ShotOptions o;
  o.sampling_radius = 0.02;
  o.shot_radius = 0.03;
  const ShotFeatures f = ComputeShotFeatures(MakeCloud(points, "hemisphere"), o);
  ASSERT_GT(f.Count(), 20);
  ASSERT_EQ(f.descriptors.rows, f.Count());
  ASSERT_EQ(f.descriptors.cols, 352);
  ASSERT_EQ(f.descriptors.type(), CV_32F);
  EXPECT_GT(f.FiniteCount(), f.Count() * 9 / 10);
  std::vector<int> rows;
  const cv::Mat finite = f.FiniteDescriptors(&rows);
  ASSERT_EQ(finite.rows, f.FiniteCount());
  for (int i = 0; i < finite.rows; ++i) EXPECT_NEAR(cv::norm(finite.row(i)), 1.0, 1e-4) << "row " << rows[i];
}

TEST(ShotFeatures, RealMilkModelTutorialCountsAndThreadIndependence) {
  const auto model = FindDataFile("pcl/milk.pcd");
  if (!model) GTEST_SKIP() << "real data not found under " << DataDir();
  ShotOptions o = ShotOptions::TutorialModel();
  o.threads = 1;
  const ShotFeatures one = ComputeShotFeatures(*model, o);
  // PCL's tutorial prints 732 model keypoints with PCL 1.8; versions differ by a few.
  EXPECT_GE(one.Count(), 700);
  EXPECT_LE(one.Count(), 760);
  EXPECT_GE(one.FiniteCount(), one.Count() - 5);
  o.threads = 2;
  const ShotFeatures two = ComputeShotFeatures(*model, o);
  ASSERT_EQ(two.Count(), one.Count());
  EXPECT_EQ(two.finite, one.finite);
  // Each descriptor is computed independently of the others, so the thread count must not change a bit of it.
  EXPECT_EQ(cv::norm(one.FiniteDescriptors(), two.FiniteDescriptors(), cv::NORM_INF), 0.0);
  for (int i = 0; i < one.Count(); ++i) ASSERT_EQ(one.keypoints[i], two.keypoints[i]);
}

// SHOT's reference frames estimated outside PCL's SHOTEstimation on the shared tree, their neighbourhoods reused by
// the descriptor: the same descriptors as PCL's own route up to the order of float sums.
TEST(ShotFeatures, SharedNeighbourhoodsGiveTheSameDescriptors) {
  const auto model = FindDataFile("pcl/milk.pcd");
  if (!model) GTEST_SKIP() << "real data not found under " << DataDir();
  ShotOptions o = ShotOptions::TutorialModel();
  o.threads = 1;
  o.share_neighbourhoods = true;
  const ShotFeatures shared = ComputeShotFeatures(*model, o);
  o.share_neighbourhoods = false;
  const ShotFeatures own = ComputeShotFeatures(*model, o);
  ASSERT_EQ(shared.Count(), own.Count());
  EXPECT_EQ(shared.finite, own.finite);
  for (int i = 0; i < own.Count(); ++i) ASSERT_EQ(shared.keypoints[i], own.keypoints[i]);
  const cv::Mat a = shared.FiniteDescriptors(), b = own.FiniteDescriptors();
  int differ = 0;
  double worst = 0;
  for (int r = 0; r < a.rows; ++r) {
    const double d = cv::norm(a.row(r), b.row(r), cv::NORM_INF);
    differ += d > 1e-4;
    worst = std::max(worst, d);
  }
  std::cout << "SHOT rows differing by > 1e-4, shared vs PCL's own neighbourhood searches: " << differ << " / " << a.rows
            << " (largest difference " << worst << ")\n";
  // Float sums in another order move the last bits only (measured 1.8e-7); a flipped reference frame or another
  // neighbour set moves a row by ~1e-1.
  EXPECT_EQ(differ, 0);
  EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace covis
