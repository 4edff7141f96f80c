#include "sw/match/knn_golden.h"

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "tests/support/test_data.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::match {
namespace {

using Knn = std::vector<std::vector<cv::DMatch>>;

Knn OpenCvKnn(const cv::Mat& query, const cv::Mat& train, int k, int norm) {
  cv::BFMatcher bf(norm);
  Knn out;
  bf.knnMatch(query, train, out, k);
  return out;
}

// Same indices, distances and order, query by query.
void ExpectSameKnn(const Knn& expected, const Knn& actual, const std::string& what) {
  ASSERT_EQ(expected.size(), actual.size()) << what;
  for (size_t q = 0; q < expected.size(); ++q) {
    ASSERT_EQ(expected[q].size(), actual[q].size()) << what << " query " << q;
    for (size_t r = 0; r < expected[q].size(); ++r) {
      const cv::DMatch& e = expected[q][r];
      const cv::DMatch& a = actual[q][r];
      ASSERT_EQ(e.queryIdx, a.queryIdx) << what << " query " << q << " rank " << r;
      ASSERT_EQ(e.trainIdx, a.trainIdx) << what << " query " << q << " rank " << r;
      ASSERT_EQ(e.distance, a.distance) << what << " query " << q << " rank " << r;
    }
  }
}

TEST(KnnGolden, EqualsBfMatcherOnRealOrbDescriptors) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  ASSERT_EQ(pairs.size(), 5u + 19u);
  int ties_seen = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto& p = pairs[i];
    ASSERT_GT(p.query.rows, 500) << p.name;
    const KnnResult& golden4 = test::GoldenK4(i);
    for (int k = 1; k <= kMaxK; ++k) {
      const KnnResult golden = test::Prefix(golden4, k);
      ExpectSameKnn(OpenCvKnn(p.query, p.train, k, cv::NORM_HAMMING), ToDMatches(golden), p.name + " k=" + std::to_string(k));
      if (k == 2) {
        for (int q = 0; q < golden.queries; ++q) ties_seen += golden.At(q, 0).distance == golden.At(q, 1).distance;
      }
    }
    // The model's own handling of k < kMaxK, on the graf pairs (the prefix property above covers the rest).
    if (i < 5) {
      for (int k = 1; k < kMaxK; ++k) {
        ASSERT_EQ(GoldenKnn(Metric::kHamming, p.query, p.train, k), test::Prefix(golden4, k)) << p.name << " k=" << k;
      }
    }
  }
  // Real ORB data must exercise the tie rule, or the comparison above proves little about it.
  EXPECT_GT(ties_seen, 100);
}

TEST(KnnGolden, EqualsBfMatcherWithManyTies) {
  // 2 levels per byte and 4 bytes: distances 0..32, hundreds of equal distances per query.
  const cv::Mat query = test::RandomDescriptors(200, 4, 2, 1);
  const cv::Mat train = test::RandomDescriptors(300, 4, 2, 2);
  for (int k = 1; k <= kMaxK; ++k) {
    ExpectSameKnn(OpenCvKnn(query, train, k, cv::NORM_HAMMING), ToDMatches(GoldenKnn(Metric::kHamming, query, train, k)),
                  "hamming ties k=" + std::to_string(k));
  }
  // Identical train rows: the lower index must win every time.
  cv::Mat same = cv::repeat(test::RandomDescriptors(1, 32, 256, 3), 10, 1);
  const KnnResult r = GoldenKnn(Metric::kHamming, same.row(0), same, 4);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(r.At(0, i), (KnnEntry{i, 0}));
}

TEST(KnnGolden, SquaredL2EqualsBfMatcherL2Sqr) {
  // OpenCV accumulates these in float; with values < 64 the distances stay far below 2^24, so its result is exact
  // and must equal the integer model.
  for (int dims : {3, 33, 352}) {
    const cv::Mat query = test::RandomDescriptors(150, dims, dims == 3 ? 3 : 64, 10 + dims);
    const cv::Mat train = test::RandomDescriptors(220, dims, dims == 3 ? 3 : 64, 20 + dims);
    for (int k = 1; k <= kMaxK; ++k) {
      ExpectSameKnn(OpenCvKnn(query, train, k, cv::NORM_L2SQR),
                    ToDMatches(GoldenKnn(Metric::kSquaredL2U8, query, train, k)),
                    "l2 dims=" + std::to_string(dims) + " k=" + std::to_string(k));
    }
  }
}

TEST(KnnGolden, FullRangeL2DistancesAreExact) {
  cv::Mat a(1, kMaxL2Dims, CV_8UC1, cv::Scalar(0));
  cv::Mat b(1, kMaxL2Dims, CV_8UC1, cv::Scalar(255));
  const KnnResult r = GoldenKnn(Metric::kSquaredL2U8, a, b, 1);
  EXPECT_EQ(r.At(0, 0).distance, 352u * 255u * 255u);  // 22,888,800: beyond float's 2^24, exact here
}

TEST(KnnGolden, TrainSmallerThanKGivesNoNeighbourSlots) {
  const cv::Mat query = test::RandomDescriptors(5, 32, 256, 4);
  const cv::Mat train = test::RandomDescriptors(2, 32, 256, 5);
  const KnnResult r = GoldenKnn(Metric::kHamming, query, train, 4);
  ASSERT_EQ(r.queries, 5);
  for (int q = 0; q < 5; ++q) {
    EXPECT_NE(r.At(q, 0).train, kNoNeighbour);
    EXPECT_NE(r.At(q, 1).train, kNoNeighbour);
    EXPECT_EQ(r.At(q, 2), (KnnEntry{kNoNeighbour, kNoDistance}));
    EXPECT_EQ(r.At(q, 3), (KnnEntry{kNoNeighbour, kNoDistance}));
  }
  ExpectSameKnn(OpenCvKnn(query, train, 4, cv::NORM_HAMMING), ToDMatches(r), "train smaller than k");
}

TEST(KnnGolden, EmptySets) {
  const cv::Mat desc = test::RandomDescriptors(3, 32, 256, 6);
  const KnnResult no_queries = GoldenKnn(Metric::kHamming, cv::Mat(), desc, 2);
  EXPECT_EQ(no_queries.queries, 0);
  EXPECT_TRUE(no_queries.entries.empty());
  const KnnResult no_train = GoldenKnn(Metric::kHamming, desc, cv::Mat(), 2);
  ASSERT_EQ(no_train.queries, 3);
  for (const KnnEntry& e : no_train.entries) EXPECT_EQ(e.train, kNoNeighbour);
  const Knn lists = ToDMatches(no_train);  // one (empty) list per query
  ASSERT_EQ(lists.size(), 3u);
  for (const auto& l : lists) EXPECT_TRUE(l.empty());
}

TEST(KnnGolden, RejectsBadInput) {
  const cv::Mat desc = test::RandomDescriptors(3, 32, 256, 7);
  cv::Mat floats(3, 32, CV_32FC1, cv::Scalar(0.5f));
  EXPECT_THROW(GoldenKnn(Metric::kHamming, floats, desc, 1), InputError);
  EXPECT_THROW(GoldenKnn(Metric::kHamming, desc, floats, 1), InputError);
  EXPECT_THROW(GoldenKnn(Metric::kHamming, desc, desc, 0), InputError);
  EXPECT_THROW(GoldenKnn(Metric::kHamming, desc, desc, kMaxK + 1), InputError);
  EXPECT_THROW(GoldenKnn(Metric::kHamming, desc, test::RandomDescriptors(3, 16, 256, 8), 1), InputError);
  EXPECT_THROW(GoldenKnn(Metric::kHamming, test::RandomDescriptors(2, 65, 256, 9), test::RandomDescriptors(2, 65, 256, 9), 1),
               InputError);
  EXPECT_THROW(GoldenKnn(Metric::kSquaredL2U8, test::RandomDescriptors(2, 353, 256, 9),
                         test::RandomDescriptors(2, 353, 256, 9), 1),
               InputError);
  try {
    GoldenKnn(Metric::kHamming, floats, desc, 1);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CV_8UC1"), std::string::npos) << e.what();
  }
}

TEST(KnnGolden, FloatReferenceIsExactL2) {
  cv::Mat query(2, 3, CV_32FC1), train(3, 3, CV_32FC1);
  query = (cv::Mat_<float>(2, 3) << 0, 0, 0, 1, 1, 1);
  train = (cv::Mat_<float>(3, 3) << 1, 0, 0, 0, 1, 0, 2, 2, 2);
  const auto r = FloatReferenceKnn(query, train, 3);
  ASSERT_EQ(r.size(), 2u);
  ASSERT_EQ(r[0].size(), 3u);
  EXPECT_EQ(r[0][0].trainIdx, 0);  // tie 1.0 vs 1.0: lower index first
  EXPECT_EQ(r[0][1].trainIdx, 1);
  EXPECT_EQ(r[0][2].trainIdx, 2);
  EXPECT_FLOAT_EQ(r[0][2].distance, 12.0f);
  EXPECT_EQ(r[1][0].trainIdx, 0);
  EXPECT_FLOAT_EQ(r[1][0].distance, 2.0f);
  cv::Mat bad = query.clone();
  bad.at<float>(1, 2) = NAN;
  EXPECT_THROW(FloatReferenceKnn(bad, train, 1), InputError);
}

}  // namespace
}  // namespace covis::match
