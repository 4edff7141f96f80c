#include "sw/match/bf_engine.h"

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/match/knn_golden.h"
#include "tests/support/test_data.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::match {
namespace {

KnnResult Bf(Metric metric, const cv::Mat& query, const cv::Mat& train, int k, BfEngineOptions options = {}) {
  auto engine = CreateBfEngine(options);
  engine->SetTrain(metric, ViewOf(train, "train"));
  return engine->Search(ViewOf(query, "query"), k);
}

TEST(BfEngine, EqualsGoldenOnRealOrbDescriptors) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto& p = pairs[i];
    for (int k = 1; k <= kMaxK; ++k) {
      ASSERT_EQ(Bf(Metric::kHamming, p.query, p.train, k), test::Prefix(test::GoldenK4(i), k)) << p.name << " k=" << k;
    }
  }
}

TEST(BfEngine, EqualsGoldenAcrossTileAndBlockSizes) {
  // Odd tile and block sizes put tile edges and partial blocks everywhere; few levels force ties across tiles.
  const BfEngineOptions shapes[] = {{1, 1}, {7, 3}, {64, 5}, {1000, 16}};
  for (int cols : {32, 5, 64}) {
    const cv::Mat query = test::RandomDescriptors(61, cols, 2, 100 + cols);
    const cv::Mat train = test::RandomDescriptors(203, cols, 2, 200 + cols);
    for (const BfEngineOptions& o : shapes) {
      for (int k = 1; k <= kMaxK; ++k) {
        ASSERT_EQ(Bf(Metric::kHamming, query, train, k, o), GoldenKnn(Metric::kHamming, query, train, k))
            << "hamming cols=" << cols << " tile=" << o.train_tile << " block=" << o.query_block << " k=" << k;
      }
    }
  }
  for (int dims : {1, 31, 33, 352}) {
    for (int levels : {3, 256}) {
      const cv::Mat query = test::RandomDescriptors(37, dims, levels, 300 + dims + levels);
      const cv::Mat train = test::RandomDescriptors(150, dims, levels, 400 + dims + levels);
      for (const BfEngineOptions& o : shapes) {
        for (int k = 1; k <= kMaxK; ++k) {
          ASSERT_EQ(Bf(Metric::kSquaredL2U8, query, train, k, o), GoldenKnn(Metric::kSquaredL2U8, query, train, k))
              << "l2 dims=" << dims << " levels=" << levels << " tile=" << o.train_tile << " k=" << k;
        }
      }
    }
  }
}

TEST(BfEngine, ExtremeL2Values) {
  // All-0 against all-255 rows: the largest distance the contract allows, through the |q|^2+|t|^2-2q.t path.
  cv::Mat train(3, kMaxL2Dims, CV_8UC1, cv::Scalar(255));
  train.row(1).setTo(0);
  cv::Mat query(2, kMaxL2Dims, CV_8UC1, cv::Scalar(0));
  query.row(1).setTo(255);
  const KnnResult r = Bf(Metric::kSquaredL2U8, query, train, 3);
  EXPECT_EQ(r, GoldenKnn(Metric::kSquaredL2U8, query, train, 3));
  EXPECT_EQ(r.At(0, 1).distance, 352u * 255u * 255u);
}

TEST(BfEngine, EmptyAndSmallSets) {
  const cv::Mat desc = test::RandomDescriptors(4, 32, 256, 9);
  EXPECT_EQ(Bf(Metric::kHamming, desc, cv::Mat(), 2), GoldenKnn(Metric::kHamming, desc, cv::Mat(), 2));
  EXPECT_EQ(Bf(Metric::kHamming, cv::Mat(), desc, 2), GoldenKnn(Metric::kHamming, cv::Mat(), desc, 2));
  EXPECT_EQ(Bf(Metric::kHamming, desc, desc.rowRange(0, 1), 4), GoldenKnn(Metric::kHamming, desc, desc.rowRange(0, 1), 4));
}

TEST(BfEngine, RejectsBadInput) {
  auto engine = CreateBfEngine();
  EXPECT_THROW(engine->SetTrain(Metric::kHamming, ViewOf(test::RandomDescriptors(2, 65, 256, 1), "train")), InputError);
  const cv::Mat shot = test::RandomDescriptors(3, kMaxL2Dims, 256, 2);
  engine->SetTrain(Metric::kSquaredL2U8, ViewOf(shot, "train"));
  EXPECT_THROW(engine->Search(ViewOf(shot, "query"), kMaxK + 1), InputError);
  EXPECT_EQ(engine->Search(ViewOf(shot, "query"), kMaxK), GoldenKnn(Metric::kSquaredL2U8, shot, shot, kMaxK));
  const cv::Mat desc = test::RandomDescriptors(4, 32, 256, 9);
  engine->SetTrain(Metric::kHamming, ViewOf(desc, "train"));
  EXPECT_THROW(engine->Search(ViewOf(test::RandomDescriptors(2, 16, 256, 1), "query"), 1), InputError);
  EXPECT_THROW(engine->Search(ViewOf(desc, "query"), 0), InputError);
  EXPECT_THROW(CreateBfEngine(BfEngineOptions{0, 8}), InputError);
}

}  // namespace
}  // namespace covis::match
