// Host CPU time of the SfM stages on real data (kitti07-mini frames 0 and 6: a pair with enough parallax), each
// stage alone with the pipeline's default options. The per-stage table of `covis bench sfm` measures the same
// stages inside the running pipeline; this isolates them. Run with --benchmark_repetitions=N on a shared machine and
// compare medians of one run. Without the data every benchmark reports an error instead of a number.
#include <random>

#include <benchmark/benchmark.h>

#include <opencv2/calib3d.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/image_io.h"
#include "sw/geometry/triangulation.h"
#include "sw/geometry/two_view.h"
#include "sw/sfm/bundle_adjustment.h"
#include "sw/sfm/front_end.h"
#include "sw/sfm/sequence.h"
#include "sw/sfm/visual_odometry.h"

namespace {
using namespace covis;
using namespace covis::sfm;

struct Pair {
  bool ok = false;
  Camera camera;
  cv::Mat gray0, gray1;
  std::vector<cv::KeyPoint> kp0, kp1;
  cv::Mat d0, d1;
  std::vector<cv::DMatch> matches;
  std::vector<Eigen::Vector2d> x0, x1;
  geometry::TwoViewResult two_view;
};

const Pair& KittiPair() {
  static const Pair pair = [] {
    Pair p;
    const auto dir = FindDataFile("kitti07-mini");
    if (!dir) return p;
    p.camera = ReadCalibration(*dir / "calib.txt");
    p.gray0 = LoadGray8(*dir / "image_0/000000.png");
    p.gray1 = LoadGray8(*dir / "image_0/000006.png");
    FrontEnd fe = CreateFrontEnd(FrontEndOptions{});
    fe.detector->detectAndCompute(p.gray0, cv::noArray(), p.kp0, p.d0);
    fe.detector->detectAndCompute(p.gray1, cv::noArray(), p.kp1, p.d1);
    const auto knn = KnnMatch(fe, p.d0, p.d1, 4, nullptr, nullptr);
    p.matches = GatedRatioMatch(knn, 4, p.d1.rows, nullptr, 0.8, 64);
    for (const cv::DMatch& m : p.matches) {
      p.x0.push_back(p.camera.Normalize(p.kp0[m.queryIdx].pt));
      p.x1.push_back(p.camera.Normalize(p.kp1[m.trainIdx].pt));
    }
    p.two_view = geometry::EstimateTwoView(p.x0, p.x1, p.camera.fx, geometry::TwoViewOptions{});
    p.ok = p.two_view.status == geometry::TwoViewStatus::kOk || p.two_view.status == geometry::TwoViewStatus::kSmallBaseline;
    return p;
  }();
  return pair;
}

bool Ready(benchmark::State& state) {
  if (KittiPair().ok) return true;
  state.SkipWithError("kitti07-mini not found (or no two-view geometry): set COVIS_DATA_DIR");
  return false;
}

void BM_Detection(benchmark::State& state) {
  if (!Ready(state)) return;
  FrontEnd fe = CreateFrontEnd(FrontEndOptions{});
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  for (auto _ : state) {
    fe.detector->detectAndCompute(KittiPair().gray0, cv::noArray(), kps, desc);
    benchmark::DoNotOptimize(desc.data);
  }
  state.counters["keypoints"] = static_cast<double>(kps.size());
}

void BM_MatchingKnn(benchmark::State& state) {
  if (!Ready(state)) return;
  FrontEnd fe = CreateFrontEnd(FrontEndOptions{});
  const int k = static_cast<int>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(KnnMatch(fe, KittiPair().d0, KittiPair().d1, k, nullptr, nullptr).size());
  state.counters["pairs"] = static_cast<double>(KittiPair().d0.rows) * KittiPair().d1.rows;
}

void BM_SelectionRatio(benchmark::State& state) {
  if (!Ready(state)) return;
  FrontEnd fe = CreateFrontEnd(FrontEndOptions{});
  const auto knn = KnnMatch(fe, KittiPair().d0, KittiPair().d1, 4, nullptr, nullptr);
  size_t n = 0;
  for (auto _ : state) {
    n = GatedRatioMatch(knn, 4, KittiPair().d1.rows, nullptr, 0.8, 64).size();
    benchmark::DoNotOptimize(n);
  }
  state.counters["matches"] = static_cast<double>(n);
}

void BM_Essential(benchmark::State& state) {
  if (!Ready(state)) return;
  geometry::TwoViewOptions o;
  o.essential = state.range(0) == 0 ? geometry::EssentialMethod::kFivePoint : geometry::EssentialMethod::kFromFundamental;
  double seconds = 0;
  int runs = 0;
  for (auto _ : state) {
    const auto r = geometry::EstimateTwoView(KittiPair().x0, KittiPair().x1, KittiPair().camera.fx, o);
    seconds += r.essential_seconds;
    ++runs;
  }
  state.counters["essential_ms"] = 1e3 * seconds / std::max(1, runs);  // E + cheirality alone
  state.SetLabel(state.range(0) == 0 ? "five-point RANSAC + recoverPose (+ triangulation)" : "8-point F RANSAC -> E (+ triangulation)");
}

void BM_Triangulation(benchmark::State& state) {
  if (!Ready(state)) return;
  const auto& p = KittiPair();
  Eigen::Matrix<double, 3, 4> P0 = Eigen::Matrix<double, 3, 4>::Zero(), P1;
  P0.leftCols<3>().setIdentity();
  P1 << p.two_view.R, p.two_view.t;
  const auto method = state.range(0) == 0 ? geometry::TriangulationMethod::kLinear : geometry::TriangulationMethod::kOptimal;
  for (auto _ : state) benchmark::DoNotOptimize(geometry::Triangulate(P0, P1, p.x0, p.x1, method).data());
  state.counters["points"] = static_cast<double>(p.x0.size());
  state.SetLabel(state.range(0) == 0 ? "linear DLT" : "optimal (Hartley-Zisserman) + DLT");
}

void BM_PnpRansac(benchmark::State& state) {
  if (!Ready(state)) return;
  const auto& p = KittiPair();
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (size_t i = 0; i < p.matches.size(); ++i) {
    if (!p.two_view.inlier[i]) continue;
    const Eigen::Vector3d& X = p.two_view.points[i];
    object.emplace_back(X.x(), X.y(), X.z());
    image.emplace_back(p.kp1[p.matches[i].trainIdx].pt.x, p.kp1[p.matches[i].trainIdx].pt.y);
  }
  const cv::Mat K = p.camera.K();
  for (auto _ : state) {
    cv::Mat rvec, tvec, inliers;
    cv::solvePnPRansac(object, image, K, cv::noArray(), rvec, tvec, false, 200, 3.0f, 0.999, inliers, cv::SOLVEPNP_EPNP);
    benchmark::DoNotOptimize(inliers.data);
  }
  state.counters["correspondences"] = static_cast<double>(object.size());
}

// One local bundle adjustment of the map after the first 40 frames of the sequence (the pipeline's own map, perturbed).
void BM_LocalBundleAdjustment(benchmark::State& state) {
  const auto dir = FindDataFile("kitti07-mini");
  if (!dir) {
    state.SkipWithError("kitti07-mini not found: set COVIS_DATA_DIR");
    return;
  }
  static const Map map = [&] {
    auto seq = OpenSequence(dir->string(), 40);
    VisualOdometry vo(*seq->Calibration(), VisualOdometryOptions{});
    while (auto f = seq->Next()) vo.Process(*f);
    Map m = vo.map();
    // The pipeline's map is already adjusted (one iteration would do). A new keyframe arrives off its optimum: the
    // newest pose off by ~5 cm and every point by ~0.5 % of its range makes the solver work as it does then.
    std::mt19937 rng(1);
    std::normal_distribution<double> g(0, 1);
    if (!m.keyframes.empty()) m.keyframes.back().pose.t += 0.05 * Eigen::Vector3d(g(rng), g(rng), g(rng));
    for (MapPoint& p : m.points) p.X += 0.005 * p.X.norm() * Eigen::Vector3d(g(rng), g(rng), g(rng));
    return m;
  }();
  if (map.keyframes.size() < 3) {
    state.SkipWithError("the first 20 frames did not initialise a map");
    return;
  }
  const VisualOdometryOptions vo;
  std::vector<int> window;
  for (int k = std::max(0, static_cast<int>(map.keyframes.size()) - vo.window_keyframes); k < static_cast<int>(map.keyframes.size()); ++k) {
    window.push_back(k);
  }
  BundleAdjustmentReport report;
  for (auto _ : state) {
    state.PauseTiming();
    Map copy = map;
    state.ResumeTiming();
    report = LocalBundleAdjust(&copy, window, KittiPair().camera, vo.bundle_adjustment, vo.front_end.scale_factor);
    // The whole struct: DoNotOptimize on its double member left a garbage value there with this GCC and
    // benchmark 1.7.1 (final_rms_px read 4.7e-310; google/benchmark#903 describes the same for doubles).
    benchmark::DoNotOptimize(report);
  }
  state.counters["poses"] = report.poses;
  state.counters["points"] = report.points;
  state.counters["observations"] = report.observations;
  state.counters["iterations"] = report.iterations;
  state.counters["final_rms_px"] = report.final_rms_px;
}

BENCHMARK(BM_Detection)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MatchingKnn)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SelectionRatio)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Essential)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Triangulation)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PnpRansac)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LocalBundleAdjustment)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
