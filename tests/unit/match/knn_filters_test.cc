#include "sw/match/knn_filters.h"

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/match/knn_golden.h"
#include "tests/support/test_data.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::match {
namespace {

void ExpectSameMatches(const std::vector<cv::DMatch>& expected, const std::vector<cv::DMatch>& actual,
                       const std::string& what) {
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(expected[i].queryIdx, actual[i].queryIdx) << what << " #" << i;
    EXPECT_EQ(expected[i].trainIdx, actual[i].trainIdx) << what << " #" << i;
    EXPECT_EQ(expected[i].distance, actual[i].distance) << what << " #" << i;
  }
}

TEST(KnnFilters, CrossCheckEqualsBfMatcherCrossCheck) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  for (size_t i = 0; i < pairs.size(); i += 3) {
    const auto& p = pairs[i];
    cv::BFMatcher bf(cv::NORM_HAMMING, /*crossCheck=*/true);
    std::vector<cv::DMatch> expected;
    bf.match(p.query, p.train, expected);
    const auto kept = CrossCheck(test::GoldenK4(i), GoldenKnn(Metric::kHamming, p.train, p.query, 1));
    ExpectSameMatches(expected, kept, p.name);
    EXPECT_GT(kept.size(), 50u) << p.name;
  }
}

TEST(KnnFilters, CrossCheckWithTiesEqualsBfMatcher) {
  const cv::Mat query = test::RandomDescriptors(150, 3, 2, 31);
  const cv::Mat train = test::RandomDescriptors(90, 3, 2, 32);
  cv::BFMatcher bf(cv::NORM_HAMMING, true);
  std::vector<cv::DMatch> expected;
  bf.match(query, train, expected);
  ExpectSameMatches(expected,
                    CrossCheck(GoldenKnn(Metric::kHamming, query, train, 2), GoldenKnn(Metric::kHamming, train, query, 2)),
                    "ties");
}

TEST(KnnFilters, RatioTestIsIntegerExact) {
  KnnResult knn(2, 4);
  knn.At(0, 0) = {3, 40};
  knn.At(0, 1) = {5, 50};  // 40 / 50 = 0.8 exactly: not kept at 0.8 (strict), kept at 0.81
  knn.At(1, 0) = {1, 10};
  knn.At(1, 1) = {2, 100};
  knn.At(2, 0) = {7, 0};
  knn.At(2, 1) = {8, 0};  // 0 < 0 is false: equal neighbours are ambiguous
  knn.At(3, 0) = {9, 5};  // only one neighbour
  const auto at_08 = RatioTest(knn, Ratio{4, 5});
  ASSERT_EQ(at_08.size(), 1u);
  EXPECT_EQ(at_08[0].queryIdx, 1);
  EXPECT_EQ(at_08[0].trainIdx, 1);
  EXPECT_EQ(RatioTest(knn, Ratio::FromDouble(0.81)).size(), 2u);
  EXPECT_EQ(Ratio::FromDouble(0.8).num, 52429u);
  EXPECT_THROW(RatioTest(KnnResult(1, 3), Ratio{}), InputError);
  EXPECT_THROW(Ratio::FromDouble(0.0), InputError);
  EXPECT_THROW(Ratio::FromDouble(1.5), InputError);
}

TEST(KnnFilters, RatioTestAgreesWithFloatFormOnRealData) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto& p = pairs[i];
    const KnnResult knn = test::Prefix(test::GoldenK4(i), 2);
    // 0.75 is exact in binary, so the float and the integer forms must agree.
    ExpectSameMatches(RatioTest(ToDMatches(knn), 0.75f), RatioTest(knn, Ratio::FromDouble(0.75)), p.name);
  }
}

TEST(KnnFilters, CrossCheckRejectsInconsistentBackward) {
  KnnResult forward(1, 1);
  forward.At(0, 0) = {5, 1};
  EXPECT_THROW(CrossCheck(forward, KnnResult(1, 2)), InputError);
}

}  // namespace
}  // namespace covis::match
