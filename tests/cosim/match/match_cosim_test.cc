// Cosimulation of the matcher: golden model == HLS C-simulation == RTL (Verilator twin, driven through its AXI
// ports with seeded TVALID gaps and TREADY back-pressure), on real ORB descriptors (graf1 x graf2..6, 19 pairs of
// 20 KITTI frames) and real SHOT352 descriptors of the PCL milk model and clorox scene, plus synthetic tie-heavy
// data, tiling and every error path.
#include "sim/match/match_twin.h"

#include <gtest/gtest.h>

#include "regs/match_regs.h"
#include "sim/match/match_csim.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/match/knn_golden.h"
#include "sw/match/match_accel_engine.h"
#include "sw/match/quantize.h"
#include "sw/recognize/shot_features.h"
#include "tests/cosim/match/shot_descriptors.h"
#include "tests/support/test_data.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::sim {
namespace {

using match::FromRecords;
using match::GoldenKnn;
using match::KnnResult;
using match::Metric;
using match::ToRecords;
using match::ViewOf;

// The twin's and the C-simulation's searches in the matcher's types.
struct TwinSearch {
  KnnResult result;
  MatchTwinStats stats;
};
TwinSearch OnTwin(MatchTwin& twin, Metric metric, const cv::Mat& query, const cv::Mat& train, int k) {
  MatchTwinRun run = twin.Run(ToRecords(metric), ToRecords(ViewOf(query, "q")), ToRecords(ViewOf(train, "t")), k);
  return {FromRecords(run.result), run.stats};
}
TwinSearch RunOnce(Metric metric, const cv::Mat& query, const cv::Mat& train, int k, const MatchTwinOptions& options) {
  MatchTwinRun run =
      RunMatchTwin(ToRecords(metric), ToRecords(ViewOf(query, "q")), ToRecords(ViewOf(train, "t")), k, options);
  return {FromRecords(run.result), run.stats};
}
KnnResult Csim(Metric metric, const cv::Mat& query, const cv::Mat& train, int k, int* runs = nullptr) {
  const CsimRun run = RunMatchCsim(ToRecords(metric), ToRecords(ViewOf(query, "q")), ToRecords(ViewOf(train, "t")), k);
  if (runs) *runs = run.runs;
  return FromRecords(run.result);
}
std::vector<uint64_t> Beats(const cv::Mat& rows) {
  std::vector<uint64_t> beats;
  drivers::match::PackRows(ToRecords(ViewOf(rows, "rows")), drivers::match::Metric::kHamming, 0, rows.rows, &beats);
  return beats;
}

MatchTwinOptions Pressured(uint64_t seed) {
  MatchTwinOptions o;
  o.seed = seed;
  o.src_gap_probability = 0.25;
  o.knn_stall_probability = 0.3;
  return o;
}

TEST(MatchCosim, TwinReportsItsBuild) {
  MatchTwin twin;
  EXPECT_EQ(twin.info().id, regs::match::kIdValue);
  EXPECT_EQ(twin.info().lanes, regs::match::kLanesDefault);
  EXPECT_EQ(twin.info().train_words, regs::match::kTrainWordsDefault);
}

TEST(MatchCosim, SyntheticHammingEveryKWithBackPressure) {
  const cv::Mat q = test::RandomDescriptors(75, 32, 2, 1), t = test::RandomDescriptors(130, 32, 2, 2);
  MatchTwin twin(Pressured(7));
  for (int k = 1; k <= 4; ++k) {
    const KnnResult golden = GoldenKnn(Metric::kHamming, q, t, k);
    const TwinSearch run = OnTwin(twin, Metric::kHamming, q, t, k);
    EXPECT_EQ(run.result, golden) << "k = " << k;
    EXPECT_EQ(run.result, Csim(Metric::kHamming, q, t, k));
  }
}

TEST(MatchCosim, SyntheticL2TiledAndShortRows) {
  MatchTwin twin(Pressured(8));
  // 400 SHOT-sized rows do not fit the 372 the on-chip memory holds: two tiles, merged on the host.
  const cv::Mat q = test::RandomDescriptors(40, 352, 3, 3), t = test::RandomDescriptors(400, 352, 3, 4);
  const TwinSearch run = OnTwin(twin, Metric::kSquaredL2U8, q, t, 3);
  EXPECT_EQ(run.stats.runs, 2);
  EXPECT_EQ(run.result, GoldenKnn(Metric::kSquaredL2U8, q, t, 3));
  for (int dims : {1, 12, 255}) {
    const cv::Mat a = test::RandomDescriptors(33, dims, 256, 5 + dims), b = test::RandomDescriptors(9, dims, 256, dims);
    EXPECT_EQ(OnTwin(twin, Metric::kSquaredL2U8, a, b, 4).result, GoldenKnn(Metric::kSquaredL2U8, a, b, 4)) << dims;
  }
}

TEST(MatchCosim, ForcedSmallTilesMergeExactly) {
  MatchTwinOptions o = Pressured(9);
  o.max_tile_rows = 37;
  MatchTwin twin(o);
  const cv::Mat q = test::RandomDescriptors(40, 32, 2, 11), t = test::RandomDescriptors(150, 32, 2, 12);
  const TwinSearch run = OnTwin(twin, Metric::kHamming, q, t, 2);
  EXPECT_EQ(run.stats.runs, 5);
  EXPECT_EQ(run.result, GoldenKnn(Metric::kHamming, q, t, 2));
}

TEST(MatchCosim, ErrorBitsEndTheRunWithoutTouchingTheStreams) {
  MatchTwin twin;
  const std::vector<uint64_t> src(8, 0);
  struct Case {
    uint32_t n_train, n_query, k, metric, dims, flags, status;
  };
  const Case cases[] = {
      {0, 1, 1, 0, 32, 0, 0x01},    {1, 0, 1, 0, 32, 0, 0x02},  {1, 1, 0, 0, 32, 0, 0x04},
      {1, 1, 5, 0, 32, 0, 0x04},    {1, 1, 1, 2, 32, 0, 0x08},  {1, 1, 1, 0, 33, 0, 0x10},
      {1, 1, 1, 1, 353, 0, 0x10},   {16385, 1, 1, 0, 32, 0, 0x20}, {373, 1, 1, 1, 352, 0, 0x20},
      {0, 1, 1, 1, 352, 1, 0x40},
  };
  for (const Case& c : cases) {
    const MatchTwin::RawRun raw = twin.RunRaw(c.n_train, c.n_query, c.k, c.metric, c.dims, 0, c.flags, src, 2000);
    EXPECT_EQ(raw.status, c.status) << c.n_train << " " << c.n_query << " " << c.k << " " << c.metric << " " << c.dims;
    EXPECT_EQ(raw.consumed, 0u);
    EXPECT_TRUE(raw.out.empty());
    // Same verdict from the HLS kernel.
    EXPECT_EQ(RunMatchCsimRaw(c.n_train, c.n_query, c.k, c.metric, c.dims, 0, c.flags, src).status,
              c.flags ? 0x40u : c.status);
  }
}

TEST(MatchCosim, KeepTrainSearchesTheOnChipSetAgain) {
  MatchTwin twin;
  const cv::Mat q = test::RandomDescriptors(20, 32, 256, 21), t = test::RandomDescriptors(50, 32, 256, 22);
  std::vector<uint64_t> src = Beats(t);
  const std::vector<uint64_t> queries = Beats(q);
  src.insert(src.end(), queries.begin(), queries.end());
  const MatchTwin::RawRun first = twin.RunRaw(50, 20, 2, 0, 32, 0, 0, src, 100000);
  const MatchTwin::RawRun again = twin.RunRaw(0, 20, 2, 0, 32, 0, 1, queries, 100000);
  ASSERT_EQ(first.status, 0u);
  EXPECT_EQ(again.status, 0u);
  EXPECT_EQ(again.out, first.out);
  EXPECT_LT(again.core_cycles, first.core_cycles);  // no train load
}

TEST(MatchCosim, MisplacedTlastIsFlagged) {
  MatchTwin twin;
  const cv::Mat q = test::RandomDescriptors(3, 32, 256, 31), t = test::RandomDescriptors(5, 32, 256, 32);
  std::vector<uint64_t> src = Beats(t);
  const std::vector<uint64_t> queries = Beats(q);
  src.insert(src.end(), queries.begin(), queries.end());
  const MatchTwin::RawRun raw = twin.RunRaw(5, 2, 1, 0, 32, 0, 0, src, 100000);
  EXPECT_EQ(raw.status, 0x80u);
  EXPECT_EQ(raw.consumed, src.size() - 4);
  ASSERT_EQ(raw.out.size(), 2u);
}

TEST(MatchCosim, HangingStreamTimesOut) {
  MatchTwin twin;
  // Announce 10 train rows but send one: the IP waits for data, the host gives up after the cycle budget.
  const std::vector<uint64_t> src(4, 0);
  EXPECT_THROW(twin.RunRaw(10, 1, 1, 0, 32, 0, 0, src, 500), DeviceError);
}

TEST(MatchCosim, RealOrbGoldenEqualsCsimEqualsRtl) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  ASSERT_EQ(pairs.size(), 5u + 19u);
  uint64_t seed = 100;
  for (const test::DescriptorPair& p : pairs) {
    const KnnResult golden = GoldenKnn(Metric::kHamming, p.query, p.train, 2);
    const KnnResult csim = Csim(Metric::kHamming, p.query, p.train, 2);
    const TwinSearch rtl = RunOnce(Metric::kHamming, p.query, p.train, 2, Pressured(seed++));
    EXPECT_EQ(csim, golden) << p.name;
    EXPECT_EQ(rtl.result, golden) << p.name;
  }
}

TEST(MatchCosim, RealShotSubsetGoldenEqualsCsimEqualsRtl) {
  const test::ShotSet& shot = test::RealShotDescriptors();
  if (shot.model.empty()) GTEST_SKIP() << "PCL data not found under " << DataDir();
  // The first 96 scene descriptors against the whole model (two tiles of on-chip memory); the full search is the
  // slow test below.
  const cv::Mat scene = shot.scene.rowRange(0, std::min(96, shot.scene.rows));
  const KnnResult golden = GoldenKnn(Metric::kSquaredL2U8, scene, shot.model, 1);
  int csim_runs = 0;
  const KnnResult csim = Csim(Metric::kSquaredL2U8, scene, shot.model, 1, &csim_runs);
  const TwinSearch rtl = RunOnce(Metric::kSquaredL2U8, scene, shot.model, 1, Pressured(5));
  EXPECT_EQ(csim, golden);
  EXPECT_EQ(csim_runs, 2);
  EXPECT_EQ(rtl.result, golden);
  EXPECT_EQ(rtl.stats.runs, 2);
}

}  // namespace
}  // namespace covis::sim
