// Quantisation and the exact integer engines on real SHOT352 descriptors (PCL tutorial: clorox scene queries
// against the milk model): what the 8-bit contract costs against exact float search, and bf == golden on them.
#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/match/bf_engine.h"
#include "sw/match/knn_golden.h"
#include "sw/match/quantize.h"
#include "sw/recognize/shot_features.h"

namespace covis::match {
namespace {

struct Shot {
  cv::Mat model, scene;
};

const Shot* TutorialShot() {
  static const Shot* shot = []() -> const Shot* {
    auto model = FindDataFile("pcl/milk.pcd"), scene = FindDataFile("pcl/milk_cartoon_all_small_clorox.pcd");
    if (!model || !scene) return nullptr;
    static Shot s;
    s.model = ComputeShotFeatures(*model, ShotOptions::TutorialModel()).FiniteDescriptors();
    s.scene = ComputeShotFeatures(*scene, ShotOptions::TutorialScene()).FiniteDescriptors();
    return &s;
  }();
  return shot;
}

#define REQUIRE_SHOT(s) \
  if (!(s)) GTEST_SKIP() << "PCL data not found under " << DataDir()

TEST(QuantizeShot, RecallAgainstExactFloatSearch) {
  const Shot* s = TutorialShot();
  REQUIRE_SHOT(s);
  ASSERT_GT(s->model.rows, 600);
  ASSERT_GT(s->scene.rows, 3000);
  QuantizeStats stats;
  const QuantizeOptions options;
  const cv::Mat qs = QuantizeU8(s->scene, options, &stats), qm = QuantizeU8(s->model, options);
  EXPECT_EQ(stats.clamped_low, 0);                       // SHOT histograms are non-negative
  EXPECT_LT(stats.saturated_high, stats.values / 1000);  // saturation stays rare at the default scale
  auto engine = CreateBfEngine();
  engine->SetTrain(Metric::kSquaredL2U8, ViewOf(qm, "model"));
  const KnnResult quantised = engine->Search(ViewOf(qs, "scene"), 1);
  const auto exact = FloatReferenceKnn(s->scene, s->model, 1);
  int same = 0, kept = 0, kept_same = 0;
  for (int q = 0; q < s->scene.rows; ++q) {
    const bool equal = quantised.At(q, 0).train == exact[q][0].trainIdx;
    same += equal;
    if (exact[q][0].distance < 0.25f) {  // the correspondences PCL's tutorial keeps
      ++kept;
      kept_same += equal;
    }
  }
  // Measured 0.979 / 0.974 at scale 384 (docs/kernels/match.md); a regression of the rule drops far below.
  EXPECT_GE(static_cast<double>(same) / s->scene.rows, 0.97);
  EXPECT_GE(static_cast<double>(kept_same) / kept, 0.965);
  // Coarser quantisation must cost recall, or the measurement above is not measuring the quantisation.
  const cv::Mat cs = QuantizeU8(s->scene, QuantizeOptions{64.0}), cm = QuantizeU8(s->model, QuantizeOptions{64.0});
  engine->SetTrain(Metric::kSquaredL2U8, ViewOf(cm, "model"));
  const KnnResult coarse = engine->Search(ViewOf(cs, "scene"), 1);
  int coarse_same = 0;
  for (int q = 0; q < s->scene.rows; ++q) coarse_same += coarse.At(q, 0).train == exact[q][0].trainIdx;
  EXPECT_LT(coarse_same, same);
}

TEST(QuantizeShot, BfEqualsGoldenOnQuantisedShot) {
  const Shot* s = TutorialShot();
  REQUIRE_SHOT(s);
  const cv::Mat qs = QuantizeU8(s->scene, QuantizeOptions{}), qm = QuantizeU8(s->model, QuantizeOptions{});
  const KnnResult golden = GoldenKnn(Metric::kSquaredL2U8, qs, qm, kMaxK);
  auto engine = CreateBfEngine();
  engine->SetTrain(Metric::kSquaredL2U8, ViewOf(qm, "model"));
  for (int k = 1; k <= kMaxK; ++k) {
    const KnnResult bf = engine->Search(ViewOf(qs, "scene"), k);
    for (int q = 0; q < bf.queries; ++q) {
      for (int r = 0; r < k; ++r) ASSERT_EQ(bf.At(q, r), golden.At(q, r)) << "query " << q << " rank " << r << " k " << k;
    }
  }
}

}  // namespace
}  // namespace covis::match
