// HLS C-simulation of match_accel (hls/match) against the golden model: both metrics, k = 1..4, tie-heavy
// synthetic data, tiling, keep_train, the stream side channels and every status bit.
#include "hls/match/match_accel.h"

#include <gtest/gtest.h>

#include "sim/match/match_csim.h"
#include "sw/core/error.h"
#include "sw/match/knn_golden.h"
#include "sw/match/match_accel_engine.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::match {
namespace {

using drivers::match::PackRows;
using drivers::match::UnpackNeighbour;
using sim::CsimRaw;
using sim::RunMatchCsimRaw;

constexpr uint32_t kMetricHamming = static_cast<uint32_t>(drivers::match::Metric::kHamming);
constexpr uint32_t kMetricSquaredL2 = static_cast<uint32_t>(drivers::match::Metric::kSquaredL2);

cv::Mat Random(int rows, int cols, int levels, unsigned seed) {
  return test::RandomDescriptors(rows, cols, levels, seed);
}

// The C-simulation of the whole search, in the matcher's types.
struct CsimRun {
  KnnResult result;
  int runs = 0;
};
CsimRun RunMatchCsim(Metric metric, const DescriptorView& query, const DescriptorView& train, int k,
                     int max_tile_rows = 0) {
  const sim::CsimRun run = sim::RunMatchCsim(ToRecords(metric), ToRecords(query), ToRecords(train), k, max_tile_rows);
  return {FromRecords(run.result), run.runs};
}

drivers::match::Neighbour Record(const KnnEntry& e) { return {e.train, e.distance}; }

TEST(MatchAccelCsim, HammingEqualsGoldenForEveryK) {
  // Two levels per byte: distances collide often, so the tie rule is exercised.
  const cv::Mat q = Random(70, 32, 2, 1), t = Random(300, 32, 2, 2);
  for (int k = 1; k <= 4; ++k) {
    const KnnResult golden = GoldenKnn(Metric::kHamming, q, t, k);
    const CsimRun run = RunMatchCsim(Metric::kHamming, ViewOf(q, "q"), ViewOf(t, "t"), k);
    EXPECT_EQ(run.result, golden) << "k = " << k;
    EXPECT_EQ(run.runs, 1);
  }
}

TEST(MatchAccelCsim, ShortHammingDescriptorsArePadded) {
  const cv::Mat q = Random(9, 13, 256, 3), t = Random(40, 13, 256, 4);
  EXPECT_EQ(RunMatchCsim(Metric::kHamming, ViewOf(q, "q"), ViewOf(t, "t"), 2).result,
            GoldenKnn(Metric::kHamming, q, t, 2));
}

TEST(MatchAccelCsim, SquaredL2EqualsGoldenAcrossDims) {
  for (int dims : {1, 7, 8, 33, 352}) {
    const cv::Mat q = Random(40, dims, 4, 10 + dims), t = Random(90, dims, 4, 20 + dims);
    for (int k : {1, 2, 4}) {
      EXPECT_EQ(RunMatchCsim(Metric::kSquaredL2U8, ViewOf(q, "q"), ViewOf(t, "t"), k).result,
                GoldenKnn(Metric::kSquaredL2U8, q, t, k))
          << "dims " << dims << " k " << k;
    }
  }
  // Full-range bytes: the largest distances (255^2 per dimension) must not overflow.
  cv::Mat q(3, 352, CV_8UC1, cv::Scalar(255)), t(5, 352, CV_8UC1, cv::Scalar(0));
  t.row(3).setTo(1);
  const KnnResult r = RunMatchCsim(Metric::kSquaredL2U8, ViewOf(q, "q"), ViewOf(t, "t"), 2).result;
  EXPECT_EQ(r, GoldenKnn(Metric::kSquaredL2U8, q, t, 2));
  EXPECT_EQ(r.At(0, 0).distance, 352u * 254u * 254u);
}

TEST(MatchAccelCsim, TilingMergesPartialResultsExactly) {
  const cv::Mat q = Random(50, 32, 2, 5), t = Random(257, 32, 2, 6);
  for (int tile : {1, 3, 64, 100}) {
    const CsimRun run = RunMatchCsim(Metric::kHamming, ViewOf(q, "q"), ViewOf(t, "t"), 3, tile);
    EXPECT_EQ(run.result, GoldenKnn(Metric::kHamming, q, t, 3)) << "tile " << tile;
    EXPECT_EQ(run.runs, (257 + tile - 1) / tile);
  }
  // SHOT-sized rows: 372 fit the default on-chip memory, so 800 need three tiles.
  const cv::Mat lq = Random(33, 352, 3, 7), lt = Random(800, 352, 3, 8);
  const CsimRun run = RunMatchCsim(Metric::kSquaredL2U8, ViewOf(lq, "q"), ViewOf(lt, "t"), 2);
  EXPECT_EQ(run.runs, 3);
  EXPECT_EQ(run.result, GoldenKnn(Metric::kSquaredL2U8, lq, lt, 2));
}

TEST(MatchAccelCsim, FewerTrainRowsThanKGiveNoNeighbourSlots) {
  const cv::Mat q = Random(4, 32, 256, 9), t = Random(2, 32, 256, 10);
  const KnnResult r = RunMatchCsim(Metric::kHamming, ViewOf(q, "q"), ViewOf(t, "t"), 4).result;
  EXPECT_EQ(r, GoldenKnn(Metric::kHamming, q, t, 4));
  EXPECT_EQ(r.At(0, 2).train, kNoNeighbour);
  EXPECT_EQ(r.At(0, 3).distance, kNoDistance);
}

TEST(MatchAccelCsim, StreamSideChannelsAndKeepTrain) {
  const cv::Mat q = Random(40, 32, 256, 11), t = Random(20, 32, 256, 12);
  std::vector<uint64_t> src;
  PackRows(ToRecords(ViewOf(t, "t")), drivers::match::Metric::kHamming, 0, t.rows, &src);
  PackRows(ToRecords(ViewOf(q, "q")), drivers::match::Metric::kHamming, 0, q.rows, &src);
  const CsimRaw raw = RunMatchCsimRaw(20, 40, 2, kMetricHamming, 32, 1000, 0, src);
  ASSERT_EQ(raw.status, 0u);
  ASSERT_EQ(raw.out.size(), 80u);
  const KnnResult golden = GoldenKnn(Metric::kHamming, q, t, 2);
  for (size_t i = 0; i < raw.out.size(); ++i) {
    KnnEntry e = golden.entries[i];
    e.train += 1000;  // train_base
    EXPECT_EQ(UnpackNeighbour(raw.out[i]), Record(e)) << i;
    EXPECT_EQ(raw.out_user[i], i % 2 == 0) << i;
    EXPECT_EQ(raw.out_last[i], i + 1 == raw.out.size()) << i;
  }
  // keep_train: queries only, the train set of the previous call is searched again.
  std::vector<uint64_t> queries;
  PackRows(ToRecords(ViewOf(q, "q")), drivers::match::Metric::kHamming, 0, q.rows, &queries);
  const CsimRaw again = RunMatchCsimRaw(0, 40, 2, kMetricHamming, 32, 1000, 1, queries);
  EXPECT_EQ(again.status, 0u);
  EXPECT_EQ(again.out, raw.out);
  // ... but not with another metric or size.
  EXPECT_EQ(RunMatchCsimRaw(0, 40, 2, kMetricSquaredL2, 32, 0, 1, queries).status, 0x40u);
  EXPECT_EQ(RunMatchCsimRaw(0, 40, 2, kMetricHamming, 31, 0, 1, queries).status, 0x40u);
}

TEST(MatchAccelCsim, BadParametersSetStatusAndTouchNoStream) {
  const std::vector<uint64_t> src(8, 0);
  struct Case {
    uint32_t n_train, n_query, k, metric, dims, flags, status;
  };
  const Case cases[] = {
      {0, 1, 1, 0, 32, 0, 0x01},  {1, 0, 1, 0, 32, 0, 0x02},    {1, 1, 0, 0, 32, 0, 0x04},
      {1, 1, 5, 0, 32, 0, 0x04},  {1, 1, 1, 2, 32, 0, 0x08},    {1, 1, 1, 0, 33, 0, 0x10},
      {1, 1, 1, 1, 353, 0, 0x10}, {1, 1, 1, 1, 0, 0, 0x10},     {16385, 1, 1, 0, 32, 0, 0x20},
      {373, 1, 1, 1, 352, 0, 0x20}, {0, 0, 0, 0, 32, 0, 0x07},
  };
  for (const Case& c : cases) {
    const CsimRaw raw = RunMatchCsimRaw(c.n_train, c.n_query, c.k, c.metric, c.dims, 0, c.flags, src);
    EXPECT_EQ(raw.status, c.status) << c.n_train << " " << c.n_query << " " << c.k << " " << c.metric << " " << c.dims;
    EXPECT_TRUE(raw.out.empty());
    EXPECT_EQ(raw.left_in_src, src.size());
  }
}

TEST(MatchAccelCsim, MisplacedTlastIsFlaggedAndTheDataStillUsed) {
  const cv::Mat q = Random(3, 32, 256, 13), t = Random(5, 32, 256, 14);
  std::vector<uint64_t> src;
  PackRows(ToRecords(ViewOf(t, "t")), drivers::match::Metric::kHamming, 0, t.rows, &src);
  PackRows(ToRecords(ViewOf(q, "q")), drivers::match::Metric::kHamming, 0, q.rows, &src);
  // One query too few announced: the last beat with TLAST is left over, and the last counted one lacks TLAST.
  const CsimRaw raw = RunMatchCsimRaw(5, 2, 1, kMetricHamming, 32, 0, 0, src);
  EXPECT_EQ(raw.status, 0x80u);
  EXPECT_EQ(raw.left_in_src, 4u);
  ASSERT_EQ(raw.out.size(), 2u);
  EXPECT_EQ(UnpackNeighbour(raw.out[1]), Record(GoldenKnn(Metric::kHamming, q, t, 1).At(1, 0)));
}

TEST(MatchAccelCsim, HostWrapperRefusesWhatTheKernelCannotTake) {
  const cv::Mat q = Random(2, 33, 256, 15), t = Random(2, 33, 256, 16);
  EXPECT_THROW(RunMatchCsim(Metric::kHamming, ViewOf(q, "q"), ViewOf(t, "t"), 1), InputError);
  EXPECT_THROW(RunMatchCsim(Metric::kSquaredL2U8, ViewOf(q, "q"), ViewOf(t, "t"), 5), InputError);
  const cv::Mat t2 = Random(2, 32, 256, 17);
  EXPECT_THROW(RunMatchCsim(Metric::kHamming, ViewOf(q, "q"), ViewOf(t2, "t"), 1), InputError);
}

}  // namespace
}  // namespace covis::match
