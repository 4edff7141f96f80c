// `covis cosim match`: golden == HLS C-sim == RTL twin on the real descriptors of a data folder, as a table with
// the twin's cycle counts.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "hls/match/match_csim.h"
#include "sw/cli/cosim_registry.h"
#include "sim/match/match_twin.h"
#include "sw/cli/args.h"
#include "sw/core/data_dir.h"
#include "drivers/device/errors.h"
#include "sw/match/knn_golden.h"
#include "sw/match/quantize.h"
#include "sw/recognize/shot_features.h"

namespace covis::sim {
namespace {

constexpr const char* kUsage =
    "usage: covis cosim match [--data DIR] [--k K] [--features N] [--backpressure SEED] [--no-shot]\n"
    "Exact k-NN on real descriptors with the golden model (sw/match), the HLS C-sim (hls/match) and the RTL\n"
    "(hw/ip/match on the Verilator twin), and prints per search: queries, train rows, golden=HLS=RTL, twin cycles\n"
    "(host clocks from the first register write to the last read, transfers included) and that time at 150 MHz.\n"
    "Searches: cv::ORB (N features) of graf1 against graf2..6 and of 19 consecutive pairs of 20 evenly spaced\n"
    "KITTI frames (Hamming, k = K); SHOT352 of the PCL tutorial (clorox scene against the milk model, quantised\n"
    "at scale 512, squared L2, k = 1). Exit code 1 on any mismatch.\n"
    "  --data DIR           data folder (default: $COVIS_DATA_DIR or the configured ../shared/data)\n"
    "  --k K                neighbours for ORB, 1..4 (default 2)\n"
    "  --features N         ORB features per image (default 1000)\n"
    "  --backpressure SEED  stream with seeded random TVALID gaps (25%) and TREADY back-pressure (30%)\n"
    "  --no-shot            skip the SHOT352 search (its twin run takes minutes)\n";

struct Search {
  std::string name;
  match::Metric metric;
  cv::Mat query, train;
  int k;
};

cv::Mat Orb(const std::filesystem::path& path, int features) {
  const cv::Mat grey = cv::imread(path.string(), cv::IMREAD_GRAYSCALE);
  if (grey.empty()) throw InputError("cannot read image " + path.string());
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  cv::ORB::create(features)->detectAndCompute(grey, cv::noArray(), kps, desc);
  return desc;
}

int RunMatchCosim(const std::vector<std::string>& argv) {
  const cli::Args args(argv, {"--data", "--k", "--features", "--backpressure"}, {"--help", "--no-shot"});
  if (args.Flag("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'\n" + kUsage);
  const std::filesystem::path dir = args.Get("--data", DataDir().string());
  const int k = args.GetInt("--k", 2);
  if (k < 1 || k > match::kMaxK) throw InputError("--k must be 1..4, got " + std::to_string(k));
  const int features = args.GetInt("--features", 1000);
  if (features < 1) throw InputError("--features must be >= 1, got " + std::to_string(features));
  MatchTwinOptions options;
  if (args.Has("--backpressure")) {
    options.seed = static_cast<uint64_t>(args.GetInt("--backpressure", 1));
    options.src_gap_probability = 0.25;
    options.knn_stall_probability = 0.3;
  }

  std::vector<Search> searches;
  const auto graf = [&](int i) { return dir / "oxford-graf" / ("graf" + std::to_string(i) + ".png"); };
  if (std::filesystem::exists(graf(1))) {
    const cv::Mat first = Orb(graf(1), features);
    for (int i = 2; i <= 6; ++i) {
      searches.push_back({"orb graf1-graf" + std::to_string(i), match::Metric::kHamming, first, Orb(graf(i), features), k});
    }
  }
  const auto kitti = [&](int f) {
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.png", f);
    return dir / "kitti07-mini" / "image_0" / name;
  };
  if (std::filesystem::exists(kitti(0))) {
    cv::Mat prev = Orb(kitti(0), features);
    for (int i = 1; i < 20; ++i) {
      cv::Mat cur = Orb(kitti(i * 8), features);
      searches.push_back({"orb kitti " + std::to_string((i - 1) * 8) + "-" + std::to_string(i * 8),
                          match::Metric::kHamming, prev, cur, k});
      prev = cur;
    }
  }
  if (!args.Flag("--no-shot") && std::filesystem::exists(dir / "pcl" / "milk.pcd")) {
    const cv::Mat model = ComputeShotFeatures(dir / "pcl" / "milk.pcd", ShotOptions::TutorialModel()).FiniteDescriptors();
    const cv::Mat scene = ComputeShotFeatures(dir / "pcl" / "milk_cartoon_all_small_clorox.pcd",
                                              ShotOptions::TutorialScene()).FiniteDescriptors();
    const match::QuantizeOptions q;
    searches.push_back({"shot352 scene x model", match::Metric::kSquaredL2U8, match::QuantizeU8(scene, q),
                        match::QuantizeU8(model, q), 1});
  }
  if (searches.empty()) throw InputError("no real data found under " + dir.string() + " (oxford-graf, kitti07-mini, pcl)");

  std::printf("%-24s %6s %6s %2s %-16s %10s %6s %12s %9s\n", "search", "query", "train", "k", "golden=HLS=RTL",
              "cycles", "tiles", "fabric_ms", "twin_s");
  int mismatches = 0;
  MatchTwin twin(options);
  for (const Search& s : searches) {
    const match::DescriptorView q = match::ViewOf(s.query, "query"), t = match::ViewOf(s.train, "train");
    const match::KnnResult golden = match::GoldenKnn(s.metric, s.query, s.train, s.k);
    const match::KnnResult csim = match::hw::RunMatchCsim(s.metric, q, t, s.k).result;
    const auto start = std::chrono::steady_clock::now();
    const MatchTwinRun rtl = twin.Run(s.metric, q, t, s.k);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const bool hls_ok = csim == golden, rtl_ok = rtl.result == golden;
    if (!hls_ok || !rtl_ok) ++mismatches;
    std::printf("%-24s %6d %6d %2d %-16s %10llu %6d %12.4f %9.2f\n", s.name.c_str(), s.query.rows, s.train.rows, s.k,
                hls_ok && rtl_ok ? "yes" : (hls_ok ? "RTL differs" : "HLS differs"),
                static_cast<unsigned long long>(rtl.stats.cycles), rtl.stats.runs,
                1e3 * rtl.stats.FabricSeconds(150e6), wall);
    std::fflush(stdout);
  }
  std::printf("twin: match_accel LANES=%u TRAIN_WORDS=%u; cycles at 150 MHz are simulated fabric time%s\n",
              twin.info().lanes, twin.info().train_words,
              args.Has("--backpressure") ? " with host-side stalls" : " with an ideal host (no stream stalls)");
  if (mismatches) std::printf("%d search(es) differ\n", mismatches);
  return mismatches ? 1 : 0;
}

}  // namespace

COVIS_COSIM_KERNEL("match", "matcher: golden == HLS == RTL on real ORB and SHOT352 descriptors", RunMatchCosim);

}  // namespace covis::sim
