// orb_kitti_protocol: ORB's KITTI relative-rotation error against cv::ORB, measured so that 10 % can be resolved.
//
// Pairs: every (i, i+1) and (i, i+5) of kitti07-mini's 160 frames (159 + 155), and within them a fixed
// subset, i = 0, 8, ..., 152 for both gaps (20 + 20). Per arm (extractor) every frame is described once and every
// pair matched once (BFMatcher Hamming 2-NN, ratio 0.8); only the seeded E-RANSAC + recoverPose runs repeat, with
// generator states 1..S for every arm (seed set A) and S+1..2S for the noise-floor arm (cv::ORB again, seed set B).
// A pair's error is the median over its S runs; an arm's figure is the median over the pairs.
//
// Arms: covis (the golden model, the contract's 64 angle bins), cv::ORB, cv::ORB with its angles rounded to the 64
// bin centres (what the angle rounding alone costs cv::ORB), cv::ORB with seed set B (the noise floor of the seeds),
// and, with --fine-bins, the golden model with a finer integer angle quantiser (experiment, fine_angle_orb.h).
//
// Statistics (sw/orb/orb_quality_stats.h): ratio of medians with a 95 % moving-block bootstrap interval over the
// pairs (block 10 on the full sets, whose neighbouring pairs share frames; block 1 on the 8-apart subset), the median
// per-pair ratio, the share of pairs where the arm is better, and the Wilcoxon signed-rank test.
//
// --csv FILE writes every run (arm, gap, i, matches, seed, error, inliers); --from-csv FILE redoes the statistics
// from such a file without touching the images; --max-seeds N then uses only the first N runs of every seed set (how
// the figures converge with the number of seeds).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core/utility.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/orb/orb.h"
#include "sw/orb/orb_quality.h"
#include "sw/orb/orb_quality_stats.h"
#include "tests/bench/orb/cv_orb_binned.h"
#include "tests/bench/orb/fine_angle_orb.h"

namespace {

constexpr int kFrames = 160;
constexpr int kNFeatures = 2000;
constexpr int kSubsetStride = 8;
constexpr int kSubsetPairs = 20;

const char* kCovis = "covis";
const char* kCvOrb = "cv::ORB";
const char* kCvOrb64 = "cv::ORB, angles at 64 bin centres";
const char* kCvOrbB = "cv::ORB, seed set B";

struct Options {
  int seeds = 25;
  int threads = 1;
  int bootstrap = 10000;
  int block = 10;
  std::vector<int> fine_bins;
  std::string csv;
  std::string from_csv;
  int max_seeds = 0;  // > 0: the statistics use only the first max_seeds runs of every arm's seed set
};

struct Pair {
  int gap, i;
};

std::vector<Pair> AllPairs() {
  std::vector<Pair> pairs;
  for (int gap : {1, 5})
    for (int i = 0; i + gap < kFrames; ++i) pairs.push_back({gap, i});
  return pairs;
}

bool InSubset(const Pair& p) { return p.i % kSubsetStride == 0 && p.i / kSubsetStride < kSubsetPairs; }

// Runs of one arm on one pair.
struct PairRuns {
  int matches = 0;
  std::vector<double> errors;  // per seed
  std::vector<int> inliers;
};
// arm name -> one entry per AllPairs() index, and the first seed of the arm's seed set
struct ArmResult {
  int first_seed = 1;
  std::vector<PairRuns> pairs;
};
using Results = std::map<std::string, ArmResult>;

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct Extractor {
  std::string name;
  std::function<cv::Ptr<cv::Feature2D>()> make;
};

struct FrameFeatures {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};

// Runs `job(k)` for k = 0..count-1 on `threads` threads.
void ParallelFor(int count, int threads, const std::function<void(int)>& job) {
  std::atomic<int> next{0};
  std::vector<std::thread> pool;
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (int k = next++; k < count; k = next++) {
      try {
        job(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
    }
  };
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

cv::Mat LoadFrame(int frame) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "kitti07-mini/image_0/%06d.png", frame);
  const auto path = covis::FindDataFile(buf);
  if (!path) throw covis::InputError(std::string(buf) + " not found under " + covis::DataDir().string());
  return covis::LoadGray8(*path);
}

// The fine-angle arm at 64 bins must be the contract itself, or its other results mean nothing.
void CheckFineArmReproducesContract(const cv::Mat& frame) {
  covis::bench::FineAngleOrb fine(kNFeatures, 64);
  auto golden = covis::Orb::create(kNFeatures, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20, "sw");
  std::vector<cv::KeyPoint> kf, kg;
  cv::Mat df, dg;
  fine.detectAndCompute(frame, cv::noArray(), kf, df, false);
  golden->detectAndCompute(frame, cv::noArray(), kg, dg);
  bool same = kf.size() == kg.size() && df.size() == dg.size() && cv::norm(df, dg, cv::NORM_HAMMING) == 0;
  for (size_t k = 0; same && k < kf.size(); ++k) same = kf[k].angle == kg[k].angle && kf[k].pt == kg[k].pt;
  if (!same) throw std::runtime_error("fine-angle arm at 64 bins differs from the golden model: experiment broken");
}

Results Measure(const Options& o) {
  const auto poses_path = covis::FindDataFile("kitti07-mini/poses.txt");
  if (!poses_path) throw covis::InputError("kitti07-mini/poses.txt not found under " + covis::DataDir().string());
  const auto poses = covis::LoadKittiPoses(*poses_path);
  if (poses.size() < kFrames) throw covis::InputError("kitti07-mini/poses.txt holds fewer than 160 poses");
  const cv::Matx33d K(707.0912, 0, 601.8873, 0, 707.0912, 183.1104, 0, 0, 1);

  std::vector<Extractor> extractors = {
      {kCovis, [] { return covis::Orb::create(kNFeatures, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20, "sw"); }},
      {kCvOrb, [] { return cv::ORB::create(kNFeatures); }},
      {kCvOrb64, [] { return cv::makePtr<covis::bench::CvOrbBinned>(kNFeatures, 64); }},
  };
  for (int bins : o.fine_bins) {
    extractors.push_back({"covis, " + std::to_string(bins) + "-bin angle (experiment)",
                          [bins] { return cv::makePtr<covis::bench::FineAngleOrb>(kNFeatures, bins); }});
  }

  std::vector<cv::Mat> frames(kFrames);
  for (int f = 0; f < kFrames; ++f) frames[f] = LoadFrame(f);
  if (!o.fine_bins.empty()) CheckFineArmReproducesContract(frames[0]);
  const std::vector<Pair> pairs = AllPairs();

  Results results;
  for (const Extractor& ex : extractors) {
    const double cpu0 = CpuSeconds();
    const auto wall0 = std::chrono::steady_clock::now();
    std::vector<FrameFeatures> features(kFrames);
    ParallelFor(kFrames, o.threads, [&](int f) {
      auto extractor = ex.make();
      extractor->detectAndCompute(frames[f], cv::noArray(), features[f].keypoints, features[f].descriptors);
    });
    std::vector<covis::RatioMatches> matches(pairs.size());
    ParallelFor(static_cast<int>(pairs.size()), o.threads, [&](int k) {
      const Pair& p = pairs[k];
      matches[k] = covis::MatchWithRatio(features[p.i].keypoints, features[p.i].descriptors,
                                         features[p.i + p.gap].keypoints, features[p.i + p.gap].descriptors);
    });
    const double cpu1 = CpuSeconds();
    // Seed set A for every arm; cv::ORB's matches also get seed set B (the noise floor).
    std::vector<std::pair<std::string, int>> runs = {{ex.name, 1}};
    if (ex.name == kCvOrb) runs.push_back({kCvOrbB, o.seeds + 1});
    for (const auto& [arm, first_seed] : runs) {
      ArmResult& r = results[arm];
      r.first_seed = first_seed;
      r.pairs.resize(pairs.size());
      ParallelFor(static_cast<int>(pairs.size()), o.threads, [&](int k) {
        const Pair& p = pairs[k];
        PairRuns& pr = r.pairs[k];
        pr.matches = static_cast<int>(matches[k].p1.size());
        pr.errors = covis::SeededRotationErrors(matches[k], K, covis::KittiRelativeRotation(poses[p.i], poses[p.i + p.gap]),
                                                first_seed, o.seeds, &pr.inliers);
      });
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    std::fprintf(stderr, "[%s] features + matches %.1f s CPU, RANSAC %.1f s CPU (%zu runs), %.1f s wall\n",
                 ex.name.c_str(), cpu1 - cpu0, CpuSeconds() - cpu1, runs.size() * pairs.size() * o.seeds, wall);
  }
  return results;
}

void WriteCsv(const Results& results, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw covis::InputError("cannot write " + path);
  out << "arm,gap,i,matches,seed,error_deg,inliers\n";
  const auto pairs = AllPairs();
  out.precision(17);
  for (const auto& [arm, r] : results)
    for (size_t k = 0; k < pairs.size(); ++k)
      for (size_t s = 0; s < r.pairs[k].errors.size(); ++s)
        out << '"' << arm << "\"," << pairs[k].gap << ',' << pairs[k].i << ',' << r.pairs[k].matches << ','
            << r.first_seed + static_cast<int>(s) << ',' << r.pairs[k].errors[s] << ',' << r.pairs[k].inliers[s]
            << '\n';
}

Results ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw covis::InputError("cannot open " + path);
  std::string line;
  std::getline(in, line);
  if (line != "arm,gap,i,matches,seed,error_deg,inliers") throw covis::InputError(path + ": not an orb_kitti_protocol CSV");
  const auto pairs = AllPairs();
  std::map<std::pair<int, int>, size_t> index;
  for (size_t k = 0; k < pairs.size(); ++k) index[{pairs[k].gap, pairs[k].i}] = k;
  Results results;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    const size_t close = line.find("\",");
    if (line.empty() || line[0] != '"' || close == std::string::npos) {
      throw covis::InputError(path + " line " + std::to_string(number) + ": malformed");
    }
    const std::string arm = line.substr(1, close - 1);
    std::istringstream rest(line.substr(close + 2));
    int gap = 0, i = 0, matches = 0, seed = 0, inliers = 0;
    double error = 0;
    char c1, c2, c3, c4;
    std::string error_text;
    if (!(rest >> gap >> c1 >> i >> c2 >> matches >> c3 >> seed >> c4) || c1 != ',' || c2 != ',' || c3 != ',' ||
        c4 != ',' || !std::getline(rest, error_text, ',') || !(rest >> inliers)) {
      throw covis::InputError(path + " line " + std::to_string(number) + ": malformed");
    }
    error = error_text == "inf" ? std::numeric_limits<double>::infinity() : std::stod(error_text);
    const auto it = index.find({gap, i});
    if (it == index.end()) throw covis::InputError(path + " line " + std::to_string(number) + ": no such pair");
    ArmResult& r = results[arm];
    if (r.pairs.empty()) {
      r.pairs.resize(pairs.size());
      r.first_seed = seed;
    }
    PairRuns& pr = r.pairs[it->second];
    pr.matches = matches;
    pr.errors.push_back(error);
    pr.inliers.push_back(inliers);
  }
  for (const auto& [arm, r] : results)
    for (size_t k = 0; k < pairs.size(); ++k)
      if (r.pairs[k].errors.empty()) {
        throw covis::InputError(path + ": arm '" + arm + "' has no runs for gap " + std::to_string(pairs[k].gap) +
                                " i " + std::to_string(pairs[k].i));
      }
  return results;
}

// Per-pair errors (median over the arm's seeds) of the pairs that pass `keep`.
std::vector<double> PairErrors(const ArmResult& r, const std::function<bool(const Pair&)>& keep, int max_seeds) {
  const auto pairs = AllPairs();
  std::vector<double> out;
  for (size_t k = 0; k < pairs.size(); ++k) {
    if (!keep(pairs[k])) continue;
    const auto& e = r.pairs[k].errors;
    const size_t n = max_seeds > 0 ? std::min(e.size(), static_cast<size_t>(max_seeds)) : e.size();
    out.push_back(covis::MedianOf(std::vector<double>(e.begin(), e.begin() + static_cast<long>(n))));
  }
  return out;
}

void Report(const Results& results, const Options& o) {
  int seeds = 0;
  for (const auto& [arm, r] : results) seeds = std::max(seeds, static_cast<int>(r.pairs[0].errors.size()));
  if (o.max_seeds > 0) seeds = std::min(seeds, o.max_seeds);
  struct Set {
    std::string name;
    std::function<bool(const Pair&)> keep;
    int block;
  };
  const int block = o.block;
  const std::vector<Set> sets = {
      {"gap 1, fixed subset (20)", [](const Pair& p) { return p.gap == 1 && InSubset(p); }, 1},
      {"gap 5, fixed subset (20)", [](const Pair& p) { return p.gap == 5 && InSubset(p); }, 1},
      {"gap 1, all (159)", [](const Pair& p) { return p.gap == 1; }, block},
      {"gap 5, all (155)", [](const Pair& p) { return p.gap == 5; }, block},
      {"both gaps, all (314)", [](const Pair&) { return true; }, block},
  };
  std::vector<std::pair<std::string, std::string>> comparisons = {
      {kCovis, kCvOrb}, {kCvOrb64, kCvOrb}, {kCvOrbB, kCvOrb}, {kCovis, kCvOrb64}};
  for (const auto& [arm, r] : results)
    if (arm.find("experiment") != std::string::npos) {
      comparisons.push_back({arm, kCvOrb});
      comparisons.push_back({arm, kCovis});
    }
  std::printf("### kitti07-mini relative rotation, every pair, %d seeds per pair (nfeatures 2000, ratio 0.8, seeded "
              "E-RANSAC 1 px / 0.999 / 1000 it. + recoverPose)\n\n",
              seeds);
  std::printf("Per pair: median over the seeds; per set: median over the pairs. CI: 95 %% bootstrap of the ratio of "
              "medians, %d resamples, paired, block length as listed. Wilcoxon: signed-rank test of a - b, z > 0 = "
              "a worse.\n\n",
              o.bootstrap);
  std::printf("| a | b | pairs | block | median a (deg) | median b (deg) | a / b | 95 %% CI | median of per-pair a/b | "
              "a better | Wilcoxon z | p |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& [a, b] : comparisons) {
    if (!results.count(a) || !results.count(b)) continue;
    for (const Set& s : sets) {
      const auto ea = PairErrors(results.at(a), s.keep, o.max_seeds), eb = PairErrors(results.at(b), s.keep, o.max_seeds);
      covis::BootstrapOptions bo;
      bo.resamples = o.bootstrap;
      bo.block = s.block;
      const auto c = covis::ComparePaired(ea, eb, bo);
      std::printf("| %s | %s | %s | %d | %.4f | %.4f | **%.3f** | %.3f – %.3f | %.3f | %d / %d | %+.2f | %.3g |\n",
                  a.c_str(), b.c_str(), s.name.c_str(), s.block, c.median_a, c.median_b, c.ratio, c.ci_low, c.ci_high,
                  c.median_item_ratio, c.a_better, c.n - c.ties, c.wilcoxon_z, c.wilcoxon_p);
    }
  }
  // Mean matches / inliers per arm (context: which arm gives E-RANSAC more to work with).
  std::printf("\n| arm | mean ratio-test matches | mean recoverPose inliers | failed runs |\n|---|---|---|---|\n");
  for (const auto& [arm, r] : results) {
    double m = 0, in = 0;
    long runs = 0, failed = 0;
    for (const PairRuns& pr : r.pairs) {
      m += pr.matches;
      for (size_t s = 0; s < pr.errors.size(); ++s) {
        in += pr.inliers[s];
        ++runs;
        if (!std::isfinite(pr.errors[s])) ++failed;
      }
    }
    std::printf("| %s | %.0f | %.0f | %ld / %ld |\n", arm.c_str(), m / r.pairs.size(), in / std::max(runs, 1L), failed,
                runs);
  }
  std::printf("\n");
}

std::vector<int> ParseList(const std::string& text) {
  std::vector<int> out;
  std::istringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      out.push_back(std::stoi(item));
    } catch (const std::exception&) {
      throw covis::InputError("--fine-bins: '" + item + "' is not a number");
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  Options o;
  const char* usage =
      "usage: orb_kitti_protocol [--seeds N] [--threads T] [--bootstrap B] [--block L] [--fine-bins 128,256] "
      "[--csv OUT] [--from-csv IN [--max-seeds N]]\n";
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string arg = argv[i];
      auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw covis::InputError(arg + " needs a value");
        return argv[++i];
      };
      auto number = [&]() {
        const std::string v = value();
        try {
          return std::stoi(v);
        } catch (const std::exception&) {
          throw covis::InputError(arg + ": '" + v + "' is not a number");
        }
      };
      if (arg == "--seeds") {
        o.seeds = number();
      } else if (arg == "--threads") {
        o.threads = number();
      } else if (arg == "--bootstrap") {
        o.bootstrap = number();
      } else if (arg == "--block") {
        o.block = number();
      } else if (arg == "--fine-bins") {
        o.fine_bins = ParseList(value());
      } else if (arg == "--csv") {
        o.csv = value();
      } else if (arg == "--max-seeds") {
        o.max_seeds = number();
      } else if (arg == "--from-csv") {
        o.from_csv = value();
      } else {
        std::cerr << usage;
        return 2;
      }
    }
    if (o.seeds < 1 || o.threads < 1) throw covis::InputError("--seeds and --threads must be >= 1");
    for (int bins : o.fine_bins) covis::bench::FineAngleQuantizer check(bins);
    const Results results = o.from_csv.empty() ? Measure(o) : ReadCsv(o.from_csv);
    if (!o.csv.empty()) WriteCsv(results, o.csv);
    Report(results, o);
  } catch (const std::exception& e) {
    std::cerr << "orb_kitti_protocol: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
