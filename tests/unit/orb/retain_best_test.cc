#include "sw/orb/retain_best.h"

#include <algorithm>
#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

namespace covis {
namespace {

TEST(RetainBestTest, TiesAtTheCutAreAllKept) {
  const std::vector<int64_t> s = {5, 9, 7, 7, 7, 1, 9};
  EXPECT_EQ(RetainBest(s, 3), (std::vector<int>{1, 2, 3, 4, 6}));  // 9, 9, then every 7
  EXPECT_EQ(RetainBest(s, 2), (std::vector<int>{1, 6}));
  EXPECT_EQ(RetainBest(s, 0), (std::vector<int>{}));
  EXPECT_EQ(RetainBest(s, 7).size(), 7u);
  EXPECT_EQ(RetainBest(s, 100).size(), 7u);
  EXPECT_TRUE(RetainBest({}, 3).empty());
}

// The same kept set as cv::KeyPointsFilter::retainBest, with many ties (FAST scores are 8-bit).
TEST(RetainBestTest, SameSetAsOpenCv) {
  cv::RNG rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    const int count = rng.uniform(1, 300);
    std::vector<cv::KeyPoint> kps;
    std::vector<int64_t> scores;
    for (int i = 0; i < count; ++i) {
      const int score = rng.uniform(0, trial % 2 ? 8 : 1000);
      kps.emplace_back(static_cast<float>(i), 0.f, 7.f, -1.f, static_cast<float>(score));
      scores.push_back(score);
    }
    const int n = rng.uniform(0, count + 5);
    cv::KeyPointsFilter::retainBest(kps, n);
    std::set<int> expected;
    for (const auto& kp : kps) expected.insert(static_cast<int>(kp.pt.x));
    const auto ours = RetainBest(scores, n);
    EXPECT_TRUE(std::is_sorted(ours.begin(), ours.end()));
    EXPECT_EQ(std::set<int>(ours.begin(), ours.end()), expected) << "trial " << trial << " n=" << n;
  }
}

}  // namespace
}  // namespace covis
