// Simulated fabric time of match_accel: cycles counted by the Verilator twin (ideal host: no stream stalls),
// transfers and register accesses included, converted at 150 MHz. The host CPU time Google Benchmark reports is
// the simulator's, not the fabric's: read the counters.
//   counters: cycles, fabric_ms (at 150 MHz), tiles, pairs_per_cycle (query x train / cycles)
#include <benchmark/benchmark.h>

#include "sim/match/match_twin.h"
#include "sw/match/knn_golden.h"
#include "sw/match/match_accel_engine.h"
#include "tests/cosim/match/shot_descriptors.h"
#include "tests/unit/match/real_descriptors.h"

namespace {

using covis::match::Metric;

void Report(benchmark::State& state, const covis::sim::MatchTwinStats& s, double pairs) {
  state.counters["cycles"] = static_cast<double>(s.cycles);
  state.counters["fabric_ms"] = 1e3 * s.FabricSeconds(150e6);
  state.counters["tiles"] = s.runs;
  state.counters["pairs_per_cycle"] = pairs / static_cast<double>(s.cycles);
}

void Run(benchmark::State& state, Metric metric, const cv::Mat& q, const cv::Mat& t, int k) {
  if (q.empty() || t.empty()) {
    state.SkipWithError("real data not found");
    return;
  }
  covis::sim::MatchTwin twin;
  covis::sim::MatchTwinStats stats;
  for (auto _ : state) {
    const covis::sim::MatchTwinRun run = twin.Run(covis::match::ToRecords(metric),
                                                  covis::match::ToRecords(covis::match::ViewOf(q, "q")),
                                                  covis::match::ToRecords(covis::match::ViewOf(t, "t")), k);
    stats = run.stats;
    if (!(covis::match::FromRecords(run.result) == covis::match::GoldenKnn(metric, q, t, k))) {
      state.SkipWithError("twin != golden");
    }
  }
  Report(state, stats, static_cast<double>(q.rows) * t.rows);
}

// The matcher's reference case: 1000 x 1000 ORB (graf1 against graf2), Hamming 2-NN.
void BM_TwinOrbGraf1Graf2K2(benchmark::State& state) {
  const auto& pairs = covis::test::RealOrbPairs();
  if (pairs.empty()) return state.SkipWithError("real data not found");
  Run(state, Metric::kHamming, pairs[0].query, pairs[0].train, 2);
}
BENCHMARK(BM_TwinOrbGraf1Graf2K2)->Iterations(1)->Unit(benchmark::kMillisecond);

// Synthetic exactly 1000 x 1000 (the real pair has fewer rows when ORB finds fewer features).
void BM_TwinHamming1000x1000K2(benchmark::State& state) {
  Run(state, Metric::kHamming, covis::test::RandomDescriptors(1000, 32, 256, 1),
      covis::test::RandomDescriptors(1000, 32, 256, 2), 2);
}
BENCHMARK(BM_TwinHamming1000x1000K2)->Iterations(1)->Unit(benchmark::kMillisecond);

// The PCL tutorial's correspondence search: every finite clorox-scene SHOT352 against the milk model, 1-NN.
void BM_TwinShotSceneModelK1(benchmark::State& state) {
  const covis::test::ShotSet& s = covis::test::RealShotDescriptors();
  Run(state, Metric::kSquaredL2U8, s.scene, s.model, 1);
}
BENCHMARK(BM_TwinShotSceneModelK1)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
