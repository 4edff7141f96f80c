#include "sw/cosim/match_cosim.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sim/match/match_csim.h"
#include "sim/match/match_twin.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/match/knn_golden.h"
#include "sw/match/match_accel_engine.h"
#include "sw/match/quantize.h"
#include "sw/recognize/shot_features.h"

namespace covis::cosim {
namespace {

struct Search {
  std::string name;
  match::Metric metric;
  cv::Mat query, train;
  int k;
};

cv::Mat Orb(const std::filesystem::path& path, int features) {
  const cv::Mat grey = ReadImage(path, cv::IMREAD_GRAYSCALE);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  cv::ORB::create(features)->detectAndCompute(grey, cv::noArray(), kps, desc);
  return desc;
}

std::vector<Search> RealSearches(const MatchCosimOptions& options) {
  const std::filesystem::path& dir = options.data;
  std::vector<Search> searches;
  const auto graf = [&](int i) { return dir / "oxford-graf" / ("graf" + std::to_string(i) + ".png"); };
  if (std::filesystem::exists(graf(1))) {
    const cv::Mat first = Orb(graf(1), options.features);
    for (int i = 2; i <= 6; ++i) {
      searches.push_back({"orb graf1-graf" + std::to_string(i), match::Metric::kHamming, first,
                          Orb(graf(i), options.features), options.k});
    }
  }
  const auto kitti = [&](int f) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.png", f);
    return dir / "kitti07-mini" / "image_0" / name;
  };
  if (std::filesystem::exists(kitti(0))) {
    cv::Mat prev = Orb(kitti(0), options.features);
    for (int i = 1; i < 20; ++i) {
      cv::Mat cur = Orb(kitti(i * 8), options.features);
      searches.push_back({"orb kitti " + std::to_string((i - 1) * 8) + "-" + std::to_string(i * 8),
                          match::Metric::kHamming, prev, cur, options.k});
      prev = cur;
    }
  }
  if (options.shot && std::filesystem::exists(dir / "pcl" / "milk.pcd")) {
    const cv::Mat model = ComputeShotFeatures(dir / "pcl" / "milk.pcd", ShotOptions::TutorialModel()).FiniteDescriptors();
    const cv::Mat scene = ComputeShotFeatures(dir / "pcl" / "milk_cartoon_all_small_clorox.pcd",
                                              ShotOptions::TutorialScene()).FiniteDescriptors();
    const match::QuantizeOptions q;
    searches.push_back({"shot352 scene x model", match::Metric::kSquaredL2U8, match::QuantizeU8(scene, q),
                        match::QuantizeU8(model, q), 1});
  }
  return searches;
}

}  // namespace

void MatchCosimOptions::Check() const {
  if (k < 1 || k > match::kMaxK) {
    throw InputError("--k must be 1.." + std::to_string(match::kMaxK) + ", got " + std::to_string(k));
  }
  if (features < 1) throw InputError("--features must be >= 1, got " + std::to_string(features));
}

int RunMatchCosim(const MatchCosimOptions& options) {
  options.Check();
  sim::MatchTwinOptions twin_options;
  if (options.backpressure) {
    twin_options.seed = *options.backpressure;
    twin_options.src_gap_probability = 0.25;
    twin_options.knn_stall_probability = 0.3;
  }
  const std::vector<Search> searches = RealSearches(options);
  if (searches.empty()) {
    throw InputError("no real data found under " + options.data.string() + " (oxford-graf, kitti07-mini, pcl)");
  }

  std::printf("%-24s %6s %6s %2s %-16s %10s %6s %12s %9s\n", "search", "query", "train", "k", "golden=HLS=RTL",
              "cycles", "tiles", "fabric_ms", "twin_s");
  int mismatches = 0;
  sim::MatchTwin twin(twin_options);
  for (const Search& s : searches) {
    const match::DescriptorView q = match::ViewOf(s.query, "query"), t = match::ViewOf(s.train, "train");
    const drivers::match::Metric metric = match::ToRecords(s.metric);
    const match::KnnResult golden = match::GoldenKnn(s.metric, q, t, s.k);
    const match::KnnResult csim =
        match::FromRecords(sim::RunMatchCsim(metric, match::ToRecords(q), match::ToRecords(t), s.k).result);
    const auto start = std::chrono::steady_clock::now();
    const sim::MatchTwinRun rtl = twin.Run(metric, match::ToRecords(q), match::ToRecords(t), s.k);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool hls_ok = csim == golden, rtl_ok = match::FromRecords(rtl.result) == golden;
    if (!hls_ok || !rtl_ok) ++mismatches;
    std::printf("%-24s %6d %6d %2d %-16s %10llu %6d %12.4f %9.2f\n", s.name.c_str(), s.query.rows, s.train.rows, s.k,
                hls_ok && rtl_ok ? "yes" : (hls_ok ? "RTL differs" : "HLS differs"),
                static_cast<unsigned long long>(rtl.stats.cycles), rtl.stats.runs,
                1e3 * rtl.stats.FabricSeconds(150e6), wall);
    std::fflush(stdout);
  }
  std::printf("twin: match_accel LANES=%u TRAIN_WORDS=%u; cycles at 150 MHz are simulated fabric time%s\n",
              twin.info().lanes, twin.info().train_words,
              options.backpressure ? " with host-side stalls" : " with an ideal host (no stream stalls)");
  if (mismatches) std::printf("%d search(es) differ\n", mismatches);
  return mismatches;
}

}  // namespace covis::cosim
