// Host CPU time of covis::Orb (sw backend) vs cv::ORB with the same nfeatures on the same images, and of each
// golden-model phase. Run with --benchmark_repetitions=N: the machine is shared, compare medians of one run.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>
#include <opencv2/features2d.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/image_io.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/orb.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_pyramid.h"

namespace {

struct BenchImage {
  const char* name;
  const char* path;
  cv::Mat gray;
};

std::vector<BenchImage>& Images() {
  static std::vector<BenchImage> images = [] {
    std::vector<BenchImage> out = {{"640x480", "rgbd-pair/1.png", {}}, {"1226x370", "kitti07-mini/image_0/000000.png", {}}};
    for (auto& image : out) {
      if (auto p = covis::FindDataFile(image.path)) image.gray = covis::LoadGray8(*p);
    }
    return out;
  }();
  return images;
}

void CvOrb(benchmark::State& state, const cv::Mat& gray, int nfeatures) {
  auto orb = cv::ORB::create(nfeatures);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  for (auto _ : state) {
    orb->detectAndCompute(gray, cv::noArray(), kps, desc);
    benchmark::DoNotOptimize(desc.data);
  }
  state.counters["keypoints"] = static_cast<double>(kps.size());
}

void CovisOrb(benchmark::State& state, const cv::Mat& gray, int nfeatures) {
  auto orb = covis::Orb::create(nfeatures, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20, "sw");
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  for (auto _ : state) {
    orb->detectAndCompute(gray, cv::noArray(), kps, desc);
    benchmark::DoNotOptimize(desc.data);
  }
  state.counters["keypoints"] = static_cast<double>(kps.size());
}

void PhasePyramid(benchmark::State& state, const cv::Mat& gray) {
  for (auto _ : state) benchmark::DoNotOptimize(covis::BuildOrbPyramid(gray, covis::OrbOptions{}).back().data);
}

void PhaseDetect(benchmark::State& state, const cv::Mat& gray) {
  const auto pyramid = covis::BuildOrbPyramid(gray, covis::OrbOptions{});
  for (auto _ : state)
    for (const auto& level : pyramid)
      benchmark::DoNotOptimize(covis::DetectOrbLevelCorners(level, cv::Mat(), covis::OrbOptions{}).size());
}

void PhaseBlur(benchmark::State& state, const cv::Mat& gray) {
  const auto pyramid = covis::BuildOrbPyramid(gray, covis::OrbOptions{});
  for (auto _ : state)
    for (const auto& level : pyramid) benchmark::DoNotOptimize(covis::GaussianBlur7(level).data);
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // cv::ORB's pyramid and blur may use OpenCV's thread pool; ours is single-threaded
  for (const auto& image : Images()) {
    if (image.gray.empty()) {
      std::fprintf(stderr, "orb_bench: %s not found under %s, skipped\n", image.path, covis::DataDir().c_str());
      continue;
    }
    for (int n : {500, 1000}) {
      const std::string suffix = std::string(image.name) + "/" + std::to_string(n);
      benchmark::RegisterBenchmark(("CvOrb/" + suffix).c_str(), CvOrb, image.gray, n)->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark(("CovisOrb/" + suffix).c_str(), CovisOrb, image.gray, n)
          ->Unit(benchmark::kMillisecond);
    }
    benchmark::RegisterBenchmark((std::string("Phase/Pyramid/") + image.name).c_str(), PhasePyramid, image.gray)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("Phase/FastAllLevels/") + image.name).c_str(), PhaseDetect, image.gray)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark((std::string("Phase/BlurAllLevels/") + image.name).c_str(), PhaseBlur, image.gray)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
