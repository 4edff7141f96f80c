// Matcher benchmarks on real descriptors: the exact SIMD engine (bf) against cv::BFMatcher and FLANN (LSH for ORB,
// randomized kd-trees for SHOT352), with recall (top-1 equal to exact search) as counters. Host CPU time, one
// thread (cv::setNumThreads(1)): the bf engine is single-threaded, like the ARM fallback it stands for.
// BM_Fabric* (when the Verilator twin is built) run the same searches on match_accel's twin: their counters
// `cycles` / `fabric_ms` are simulated fabric time at 150 MHz, transfers included; their own time is the simulator's.
//
//   build-*/tests/bench/match_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <cstdio>
#include <map>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/image_io.h"
#include "sw/match/bf_engine.h"
#include "sw/match/knn_golden.h"
#include "sw/match/matcher.h"
#include "sw/match/quantize.h"
#include "sw/recognize/shot_features.h"
#ifdef COVIS_MATCH_BENCH_TWIN
#include "sim/match/match_twin.h"
#include "sw/match/match_accel_engine.h"
#endif

namespace covis::match {
namespace {

struct Pair {
  cv::Mat query, train;
  KnnResult exact_int;                          // exact integer k=1 (Hamming, or quantised L2 at the default scale)
  std::vector<std::vector<cv::DMatch>> exact_float;  // SHOT only: exact float L2 k=1
  bool ok = false;
};

// ORB pair: graf1 x graf3 with `n` features each (real images, moderate viewpoint change).
const Pair& OrbPair(int n) {
  static std::map<int, Pair> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  Pair p;
  auto a = FindDataFile("oxford-graf/graf1.png"), b = FindDataFile("oxford-graf/graf3.png");
  if (a && b) {
    std::vector<cv::KeyPoint> kps;
    cv::ORB::create(n)->detectAndCompute(LoadGray8(*a), cv::noArray(), kps, p.query);
    cv::ORB::create(n)->detectAndCompute(LoadGray8(*b), cv::noArray(), kps, p.train);
    p.exact_int = GoldenKnn(Metric::kHamming, p.query, p.train, 1);
    p.ok = true;
  }
  return cache.emplace(n, std::move(p)).first->second;
}

// SHOT352 of the PCL tutorial: scene (clorox, ~3700 keypoints) queries against the milk model (~730), finite rows.
const Pair& ShotPair() {
  static Pair p = [] {
    Pair s;
    auto model = FindDataFile("pcl/milk.pcd"), scene = FindDataFile("pcl/milk_cartoon_all_small_clorox.pcd");
    if (!model || !scene) return s;
    s.train = ComputeShotFeatures(*model, ShotOptions::TutorialModel()).FiniteDescriptors();
    s.query = ComputeShotFeatures(*scene, ShotOptions::TutorialScene()).FiniteDescriptors();
    const QuantizeOptions q;
    s.exact_int = GoldenKnn(Metric::kSquaredL2U8, QuantizeU8(s.query, q), QuantizeU8(s.train, q), 1);
    s.exact_float = FloatReferenceKnn(s.query, s.train, 1);
    s.ok = true;
    return s;
  }();
  return p;
}

// Fraction of queries whose top-1 train index equals the reference's; and whose top-1 distance does (ties).
void SetRecall(benchmark::State& state, const std::vector<std::vector<cv::DMatch>>& got, const KnnResult& exact) {
  int same_index = 0, same_distance = 0;
  for (int q = 0; q < exact.queries; ++q) {
    if (got[q].empty()) continue;
    same_index += got[q][0].trainIdx == exact.At(q, 0).train;
    same_distance += got[q][0].distance == static_cast<float>(exact.At(q, 0).distance);
  }
  state.counters["recall_index"] = static_cast<double>(same_index) / exact.queries;
  state.counters["recall_distance"] = static_cast<double>(same_distance) / exact.queries;
}

// recall_float: top-1 index equal to exact float search over all queries; recall_kept: the same over the queries
// the PCL tutorial keeps (exact squared distance < 0.25), the correspondences that reach the grouping stage.
void SetFloatRecall(benchmark::State& state, const std::vector<std::vector<cv::DMatch>>& got,
                    const std::vector<std::vector<cv::DMatch>>& exact) {
  int same = 0, kept = 0, kept_same = 0;
  for (size_t q = 0; q < exact.size(); ++q) {
    const bool equal = !got[q].empty() && got[q][0].trainIdx == exact[q][0].trainIdx;
    same += equal;
    if (exact[q][0].distance < 0.25f) {
      ++kept;
      kept_same += equal;
    }
  }
  state.counters["recall_float"] = static_cast<double>(same) / exact.size();
  state.counters["recall_kept"] = kept ? static_cast<double>(kept_same) / kept : 0.0;
  state.counters["kept"] = kept;
}

void SetShape(benchmark::State& state, const Pair& p) {
  state.counters["queries"] = p.query.rows;
  state.counters["train"] = p.train.rows;
}

// ---- ORB (Hamming, 256 bit), k = 2 ----

void BM_OrbBf(benchmark::State& state) {
  const Pair& p = OrbPair(static_cast<int>(state.range(0)));
  if (!p.ok) return state.SkipWithError("real data missing");
  auto engine = CreateBfEngine();
  KnnResult r;
  for (auto _ : state) {
    engine->SetTrain(Metric::kHamming, ViewOf(p.train, "train"));
    r = engine->Search(ViewOf(p.query, "query"), 2);
    benchmark::DoNotOptimize(r.entries.data());
  }
  SetShape(state, p);
  SetRecall(state, ToDMatches(r), p.exact_int);
}

void BM_OrbCvBFMatcher(benchmark::State& state) {
  const Pair& p = OrbPair(static_cast<int>(state.range(0)));
  if (!p.ok) return state.SkipWithError("real data missing");
  cv::BFMatcher bf(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> m;
  for (auto _ : state) {
    m.clear();
    bf.knnMatch(p.query, p.train, m, 2);
  }
  SetShape(state, p);
  SetRecall(state, m, p.exact_int);
}

void BM_OrbGolden(benchmark::State& state) {
  const Pair& p = OrbPair(static_cast<int>(state.range(0)));
  if (!p.ok) return state.SkipWithError("real data missing");
  for (auto _ : state) benchmark::DoNotOptimize(GoldenKnn(Metric::kHamming, p.query, p.train, 2).entries.data());
  SetShape(state, p);
}

// FLANN LSH through covis::Matcher (index build + search, as a matcher is used on a new frame pair).
void BM_OrbFlannLsh(benchmark::State& state) {
  const Pair& p = OrbPair(static_cast<int>(state.range(0)));
  if (!p.ok) return state.SkipWithError("real data missing");
  MatcherOptions o;
  o.accel.backend = accel::Backend::kOff;
  o.search = SoftwareSearch::kFlann;
  o.flann.lsh_table_number = static_cast<int>(state.range(1));
  o.flann.lsh_key_size = static_cast<int>(state.range(2));
  o.flann.lsh_multi_probe_level = static_cast<int>(state.range(3));
  std::vector<std::vector<cv::DMatch>> m;
  for (auto _ : state) {
    auto matcher = Matcher::Create(o);
    matcher->knnMatch(p.query, p.train, m, 2);
  }
  SetShape(state, p);
  SetRecall(state, m, p.exact_int);
}

// ---- SHOT352 (squared L2), k = 1, scene queries against model train ----

void BM_ShotBf(benchmark::State& state) {
  const Pair& p = ShotPair();
  if (!p.ok) return state.SkipWithError("real data missing");
  MatcherOptions o;
  o.accel.backend = accel::Backend::kOff;
  o.norm = cv::NORM_L2SQR;
  std::vector<std::vector<cv::DMatch>> m;
  for (auto _ : state) {  // quantisation of both sets included
    auto matcher = Matcher::Create(o);
    matcher->knnMatch(p.query, p.train, m, 1);
  }
  SetShape(state, p);
  SetFloatRecall(state, m, p.exact_float);
}

void BM_ShotCvBFMatcher(benchmark::State& state) {
  const Pair& p = ShotPair();
  if (!p.ok) return state.SkipWithError("real data missing");
  cv::BFMatcher bf(cv::NORM_L2SQR);
  std::vector<std::vector<cv::DMatch>> m;
  for (auto _ : state) {
    m.clear();
    bf.knnMatch(p.query, p.train, m, 1);
  }
  SetShape(state, p);
  SetFloatRecall(state, m, p.exact_float);
}

void BM_ShotFlannKdTree(benchmark::State& state) {
  const Pair& p = ShotPair();
  if (!p.ok) return state.SkipWithError("real data missing");
  MatcherOptions o;
  o.accel.backend = accel::Backend::kOff;
  o.search = SoftwareSearch::kFlann;
  o.norm = cv::NORM_L2SQR;
  o.flann.kdtree_trees = static_cast<int>(state.range(0));
  o.flann.checks = static_cast<int>(state.range(1));
  std::vector<std::vector<cv::DMatch>> m;
  for (auto _ : state) {
    auto matcher = Matcher::Create(o);
    matcher->knnMatch(p.query, p.train, m, 1);
  }
  SetShape(state, p);
  SetFloatRecall(state, m, p.exact_float);
}

// What quantisation costs: recall@1 of the exact quantised search against exact float search, per scale.
void BM_ShotQuantisedRecall(benchmark::State& state) {
  const Pair& p = ShotPair();
  if (!p.ok) return state.SkipWithError("real data missing");
  const QuantizeOptions q{static_cast<double>(state.range(0))};
  QuantizeStats stats;
  cv::Mat qq, qt;
  for (auto _ : state) {
    qq = QuantizeU8(p.query, q, &stats);
    qt = QuantizeU8(p.train, q);
  }
  auto engine = CreateBfEngine();
  engine->SetTrain(Metric::kSquaredL2U8, ViewOf(qt, "train"));
  SetFloatRecall(state, ToDMatches(engine->Search(ViewOf(qq, "query"), 1)), p.exact_float);
  state.counters["saturated"] = static_cast<double>(stats.saturated_high) / stats.values;
}

#ifdef COVIS_MATCH_BENCH_TWIN
// The same search on the twin of match_accel (ideal host: no stream gaps); checked equal to the golden model.
void FabricRun(benchmark::State& state, Metric metric, const cv::Mat& q, const cv::Mat& t, int k) {
  sim::MatchTwin twin;
  sim::MatchTwinRun run;
  for (auto _ : state) run = twin.Run(ToRecords(metric), ToRecords(ViewOf(q, "q")), ToRecords(ViewOf(t, "t")), k);
  if (!(FromRecords(run.result) == GoldenKnn(metric, q, t, k))) return state.SkipWithError("twin result != golden");
  state.counters["cycles"] = static_cast<double>(run.stats.cycles);
  state.counters["fabric_ms"] = 1e3 * run.stats.FabricSeconds(150e6);
  state.counters["tiles"] = run.stats.runs;
  state.counters["lanes"] = metric == Metric::kHamming ? twin.info().lanes : twin.info().l2_lanes;
}

void BM_FabricOrb(benchmark::State& state) {
  const Pair& p = OrbPair(static_cast<int>(state.range(0)));
  if (!p.ok) return state.SkipWithError("real data missing");
  FabricRun(state, Metric::kHamming, p.query, p.train, 2);
  SetShape(state, p);
}

// Exactly 1000 x 1000 (ORB may find fewer features): the case of the matcher's cycle target.
void BM_FabricHamming1000(benchmark::State& state) {
  cv::Mat q(1000, 32, CV_8UC1), t(1000, 32, CV_8UC1);
  cv::randu(q, 0, 256);
  cv::randu(t, 0, 256);
  FabricRun(state, Metric::kHamming, q, t, 2);
}

void BM_FabricShot(benchmark::State& state) {
  const Pair& p = ShotPair();
  if (!p.ok) return state.SkipWithError("real data missing");
  const QuantizeOptions qo;
  const cv::Mat q = QuantizeU8(p.query, qo), t = QuantizeU8(p.train, qo);
  FabricRun(state, Metric::kSquaredL2U8, q, t, 1);
  SetShape(state, p);
  SetFloatRecall(state, ToDMatches(GoldenKnn(Metric::kSquaredL2U8, q, t, 1)), p.exact_float);
}

BENCHMARK(BM_FabricOrb)->Arg(1000)->Arg(2000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FabricHamming1000)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FabricShot)->Iterations(1)->Unit(benchmark::kMillisecond);
#endif

BENCHMARK(BM_OrbBf)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrbCvBFMatcher)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrbGolden)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OrbFlannLsh)
    ->Args({1000, 12, 20, 2})->Args({1000, 6, 12, 1})->Args({1000, 20, 15, 2})
    ->Args({2000, 12, 20, 2})->Args({2000, 6, 12, 1})->Args({2000, 20, 15, 2})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShotBf)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShotCvBFMatcher)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShotFlannKdTree)
    ->Args({4, 16})->Args({4, 32})->Args({4, 64})->Args({4, 128})->Args({4, 512})->Args({1, -1})
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ShotQuantisedRecall)->Arg(128)->Arg(192)->Arg(255)->Arg(320)->Arg(384)->Arg(448)->Arg(512)->Arg(1024)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace covis::match

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
