// The accelerators through their drivers on the PL twin (board-identical path: GP0 register accesses, stream DMA,
// DDR model at 8 B/cycle), and the twin's own speed. Two kinds of numbers, kept apart:
//   fabric_cycles / fabric_ms  simulated fabric time of one call at 150 MHz, transfers included (what a board
//                              would take if the RTL met timing at that clock);
//   twin_Mcycles_per_s         simulated cycles per second of host time: how fast the Verilated PL runs here.
// Google Benchmark's own time column is host time of the simulation, not fabric time.
#include <benchmark/benchmark.h>

#include <chrono>

#include "sw/accel/accelerator.h"
#include "sw/core/data_dir.h"
#include "sw/fast/fast_detector.h"
#include "sw/match/knn_golden.h"
#include "sw/match/match_accel_engine.h"
#include "tests/cosim/match/shot_descriptors.h"
#include "tests/support/test_data.h"
#include "tests/unit/match/real_descriptors.h"

namespace {

using covis::match::DescriptorView;
using covis::match::Metric;

void Report(benchmark::State& state, uint64_t cycles, double clock_hz, double wall_seconds) {
  state.counters["fabric_cycles"] = static_cast<double>(cycles);
  state.counters["fabric_ms"] = 1e3 * static_cast<double>(cycles) / clock_hz;
  state.counters["twin_Mcycles_per_s"] = static_cast<double>(cycles) / wall_seconds / 1e6;
}

void RunFast(benchmark::State& state, const cv::Mat& image) {
  if (image.empty()) return state.SkipWithError("real data not found");
  covis::FastDetectorOptions options;
  options.accel.backend = covis::accel::Backend::kSim;
  options.accel.timeout = std::chrono::milliseconds(500);  // fabric time
  options.accel.log = false;
  const std::unique_ptr<covis::FastDetector> fast = covis::FastDetector::Create(options);
  const auto expected = covis::DetectFast9(image, options.fast);
  fast->Detect(image);  // opens the twin and the driver outside the measured calls
  covis::AccelRunStats s;
  double wall_seconds = 0.0;
  for (auto _ : state) {
    const auto before = std::chrono::steady_clock::now();
    const auto corners = fast->Detect(image);
    wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - before).count();
    s = fast->last_run();
    if (corners != expected || s.backend != "sim") {
      return state.SkipWithError(("twin != golden or fallback: " + fast->last_fallback_reason()).c_str());
    }
  }
  Report(state, s.fabric_cycles, s.clock_hz, wall_seconds);
  state.counters["pixels"] = static_cast<double>(image.total());
}

void BM_FastTopGraf1(benchmark::State& state) {
  const auto path = covis::FindDataFile("oxford-graf/graf1.png");
  RunFast(state, path ? covis::test::LoadGrayOrEmpty(*path) : cv::Mat());
}
BENCHMARK(BM_FastTopGraf1)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_FastTopKitti(benchmark::State& state) {
  const auto frames = covis::test::KittiFrames(1);
  RunFast(state, frames.empty() ? cv::Mat() : covis::test::LoadGrayOrEmpty(frames[0].path));
}
BENCHMARK(BM_FastTopKitti)->Iterations(1)->Unit(benchmark::kMillisecond);

DescriptorView View(const cv::Mat& m) { return DescriptorView{m.data, m.rows, m.cols, m.step[0]}; }

covis::accel::AccelOptions MatchSim() {
  covis::accel::AccelOptions o;
  o.backend = covis::accel::Backend::kSim;
  o.timeout = std::chrono::milliseconds(500);  // fabric time
  o.log = false;
  return o;
}

// One SetTrain + Search per iteration: the train set is streamed (not kept on chip), as a pipeline that matches
// every new frame against the last one does.
void RunMatch(benchmark::State& state, Metric metric, const cv::Mat& q, const cv::Mat& t, int k) {
  if (q.empty() || t.empty()) return state.SkipWithError("real data not found");
  covis::match::MatchAccelEngine accel(covis::accel::Accelerator::Create(MatchSim()));
  const auto expected = covis::match::GoldenKnn(metric, View(q), View(t), k);
  covis::drivers::MatchRunStats s;
  for (auto _ : state) {
    accel.SetTrain(metric, View(t));
    if (!(accel.Search(View(q), k) == expected) || accel.fallback().last_backend() != "sim") {
      return state.SkipWithError(("twin != golden or fallback: " + accel.fallback().last_reason()).c_str());
    }
    s = accel.last_driver_run();
  }
  Report(state, s.cycles, s.clock_hz, s.wall_seconds);
  state.counters["ip_cycles"] = static_cast<double>(s.core_cycles);
  state.counters["runs"] = s.runs;
  state.counters["lanes"] = accel.driver() ? accel.driver()->lanes() : 0;
}

void BM_MatchTopOrbGraf1Graf2K2(benchmark::State& state) {
  const auto& pairs = covis::test::RealOrbPairs();
  if (pairs.empty()) return state.SkipWithError("real data not found");
  RunMatch(state, Metric::kHamming, pairs[0].query, pairs[0].train, 2);
}
BENCHMARK(BM_MatchTopOrbGraf1Graf2K2)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_MatchTopHamming1000x1000K2(benchmark::State& state) {
  RunMatch(state, Metric::kHamming, covis::test::RandomDescriptors(1000, 32, 256, 1),
           covis::test::RandomDescriptors(1000, 32, 256, 2), 2);
}
BENCHMARK(BM_MatchTopHamming1000x1000K2)->Iterations(1)->Unit(benchmark::kMillisecond);

// The PCL tutorial's correspondence search (clorox scene SHOT352 against the milk model, 1-NN), tiled.
void BM_MatchTopShotSceneModelK1(benchmark::State& state) {
  const covis::test::ShotSet& s = covis::test::RealShotDescriptors();
  RunMatch(state, Metric::kSquaredL2U8, s.scene, s.model, 1);
}
BENCHMARK(BM_MatchTopShotSceneModelK1)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
