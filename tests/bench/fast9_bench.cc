// covis::DetectFast9 against cv::FAST(t, NMS, TYPE_9_16) on real images, host CPU time, one thread.
//   build-*/tests/bench/fast9_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <cstdio>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "sw/core/data_dir.h"
#include "sw/fast/fast9.h"
#include "tests/support/test_data.h"

namespace {

constexpr int kThreshold = 20;

struct BenchImage {
  const char* label;     // shown in the benchmark name
  const char* relative;  // under the data folder
};

// 640x480: the first RGB-D pair colour frame (converted to grey as everywhere else); 1226x370: KITTI 07 frame 0;
// 800x640: graf1, for a third size.
constexpr BenchImage kImages[] = {
    {"rgbd1_640x480", "rgbd-pair/1.png"},
    {"kitti07_000000_1226x370", "kitti07-mini/image_0/000000.png"},
    {"graf1_800x640", "oxford-graf/graf1.png"},
};

cv::Mat Load(const BenchImage& image, benchmark::State& state) {
  const auto path = covis::FindDataFile(image.relative);
  cv::Mat gray = path ? covis::test::LoadGrayOrEmpty(*path) : cv::Mat();
  if (gray.empty()) state.SkipWithError((std::string("real data not found: ") + image.relative).c_str());
  return gray;
}

void BM_CovisFast9(benchmark::State& state, BenchImage image) {
  const cv::Mat gray = Load(image, state);
  if (gray.empty()) return;
  size_t corners = 0;
  for (auto _ : state) {
    auto result = covis::DetectFast9(gray, {kThreshold});
    corners = result.size();
    benchmark::DoNotOptimize(result.data());
  }
  state.counters["corners"] = static_cast<double>(corners);
}

void BM_OpenCvFast(benchmark::State& state, BenchImage image) {
  const cv::Mat gray = Load(image, state);
  if (gray.empty()) return;
  cv::setNumThreads(1);
  std::vector<cv::KeyPoint> kps;
  for (auto _ : state) {
    kps.clear();
    cv::FAST(gray, kps, kThreshold, true, cv::FastFeatureDetector::TYPE_9_16);
    benchmark::DoNotOptimize(kps.data());
  }
  state.counters["corners"] = static_cast<double>(kps.size());
}

// The plain definition, for scale (not a target).
void BM_CovisFast9Reference(benchmark::State& state, BenchImage image) {
  const cv::Mat gray = Load(image, state);
  if (gray.empty()) return;
  for (auto _ : state) {
    auto result = covis::DetectFast9Reference(gray, {kThreshold});
    benchmark::DoNotOptimize(result.data());
  }
}

// Interleaved per image so that both sides of a ratio run close together in time on a shared machine.
const bool kRegistered = [] {
  for (const BenchImage& image : kImages) {
    benchmark::RegisterBenchmark((std::string("covis_DetectFast9/") + image.label).c_str(), BM_CovisFast9, image)
        ->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark((std::string("cv_FAST/") + image.label).c_str(), BM_OpenCvFast, image)
        ->Unit(benchmark::kMicrosecond);
  }
  benchmark::RegisterBenchmark("covis_DetectFast9Reference/rgbd1_640x480", BM_CovisFast9Reference, kImages[0])
      ->Unit(benchmark::kMicrosecond);
  return true;
}();

}  // namespace

BENCHMARK_MAIN();
