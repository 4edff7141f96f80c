// covis match: k-NN descriptor matching of two images or two saved feature files, on any matcher backend.
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>

#include "sw/cli/accel_option.h"
#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/file_storage_checks.h"
#include "sw/core/image_io.h"
#include "sw/match/knn_filters.h"
#include "sw/match/knn_golden.h"
#include "sw/match/matcher.h"

namespace covis {
namespace {

constexpr const char* kUsage =
    "usage: covis match --query A --train B [--accel auto|board|sim|off] [--search bf|flann] [--k 2] [--ratio R]\n"
    "                   [--cross-check] [--csv matches.csv] [--force] [--nfeatures 1000] [--norm hamming|l2|l2sqr]\n"
    "                   [--scale 384] [--checks 32] [--lsh T,K,P] [--trees 4]\n"
    "\n"
    "Exact (or, with --search flann, approximate) k-nearest-neighbour matching of the descriptors of A against B.\n"
    "A and B are images (ORB, 256-bit, is computed) or feature files written by `covis orb --save` (cv::FileStorage\n"
    "with a 'descriptors' matrix and optionally 'keypoints'; .yml, .yml.gz, .xml, .json).\n"
    "  --k N           neighbours per query, 1..4 (default 2)\n"
    "  --ratio R       Lowe's ratio test: keep a query's best match when d1 < R * d2 (needs k >= 2), R in (0, 1]\n"
    "  --cross-check   keep only mutual best matches (A->B best is B->A best)\n"
    "  --csv F         write the matches to F with header query,rank,train,distance (refuses to overwrite without\n"
    "                  --force); with --ratio or --cross-check only the kept best matches (rank 0) are written\n"
    "  --nfeatures N   ORB features per image when A or B is an image (default 1000)\n"
    "  --norm N        hamming for CV_8U binary descriptors (default), l2sqr (default for CV_32F) or l2\n"
    "  --scale S       quantisation scale for float descriptors on the exact backends (default 384)\n"
    "  --checks N      FLANN leaves visited per query (default 32; -1 = unlimited)\n"
    "  --lsh T,K,P     FLANN LSH table number, key size, multi-probe level (default 12,20,2)\n"
    "  --trees N       FLANN randomized kd-trees for float descriptors (default 4)\n";

struct Features {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
};

bool IsFeatureFile(const std::string& path) {
  for (const char* ext : {".yml", ".yaml", ".yml.gz", ".yaml.gz", ".xml", ".xml.gz", ".json", ".json.gz"}) {
    const std::string e(ext);
    if (path.size() >= e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0) return true;
  }
  return false;
}

constexpr std::uintmax_t kMaxFeatureFileBytes = std::uintmax_t{1} << 30;

// cv::ORB keeps keypoints 31 pixels (its edge threshold) from every border, so a smaller image has none.
constexpr int kOrbMinSide = 2 * 31 + 1;

// The one place that decides which ORB the command runs on images (cv::ORB until covis::Orb is the default).
Features ComputeOrb(const cv::Mat& gray, int nfeatures, const std::string& path) {
  if (gray.cols < kOrbMinSide || gray.rows < kOrbMinSide) {
    throw InputError(path + ": " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                     " is too small for ORB (at least " + std::to_string(kOrbMinSide) + "x" +
                     std::to_string(kOrbMinSide) + ": 31-pixel borders)");
  }
  Features f;
  cv::ORB::create(nfeatures)->detectAndCompute(gray, cv::noArray(), f.keypoints, f.descriptors);
  if (f.descriptors.empty()) throw InputError(path + ": ORB found no features (a flat image?)");
  return f;
}

Features LoadFeatures(const std::string& path, int nfeatures) {
  if (!std::filesystem::exists(path)) throw InputError("file " + path + " does not exist");
  if (!IsFeatureFile(path)) return ComputeOrb(LoadGray8(path), nfeatures, path);
  // cv::FileStorage reads the whole file into memory: a device or an oversized file is refused first.
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError("feature file " + path + " is not a regular file");
  if (std::filesystem::file_size(path, ec) > kMaxFeatureFileBytes) {
    throw InputError("feature file " + path + " is larger than " + std::to_string(kMaxFeatureFileBytes >> 20) +
                     " MiB (a million ORB descriptors take about 150 MB)");
  }
  CheckFileStorageText(path, "feature file " + path);
  Features f;
  try {
    cv::FileStorage fs(path, cv::FileStorage::READ);
    if (!fs.isOpened()) throw InputError("cannot read feature file " + path);
    const cv::FileNode desc = fs["descriptors"];
    if (desc.empty() || desc.isNone()) throw InputError("feature file " + path + " has no 'descriptors' node");
    CheckMatrixNode(desc, "feature file " + path + ": descriptors");
    cv::read(desc, f.descriptors);
    const cv::FileNode kps = fs["keypoints"];
    if (!kps.empty() && !kps.isNone()) cv::read(kps, f.keypoints);
  } catch (const cv::Exception& e) {
    throw InputError("feature file " + path + " is corrupt or not a cv::FileStorage file: " + e.err);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // OpenCV's YAML parser lets std::length_error and the like escape on some corrupt files.
    throw InputError("feature file " + path + " is corrupt or not a cv::FileStorage file: " + e.what());
  }
  if (f.descriptors.empty()) throw InputError("feature file " + path + ": 'descriptors' is empty or not a matrix");
  if (f.descriptors.type() != CV_8UC1 && f.descriptors.type() != CV_32FC1) {
    throw InputError("feature file " + path + ": descriptors must be CV_8UC1 (binary) or CV_32FC1, got " +
                     cv::typeToString(f.descriptors.type()));
  }
  if (!f.keypoints.empty() && static_cast<int>(f.keypoints.size()) != f.descriptors.rows) {
    throw InputError("feature file " + path + ": " + std::to_string(f.keypoints.size()) + " keypoints but " +
                     std::to_string(f.descriptors.rows) + " descriptor rows");
  }
  return f;
}

int RunMatchCommand(const std::vector<std::string>& argv) {
  for (const auto& a : argv) {
    if (a == "--help" || a == "-h") {
      std::cout << kUsage << cli::AccelUsage() << cli::SearchUsage();
      return 0;
    }
  }
  const cli::Args args(argv,
                       cli::WithSearchOption(cli::WithAccelOptions(
                           {"--query", "--train", "--k", "--ratio", "--csv", "--nfeatures", "--norm", "--scale",
                            "--checks", "--lsh", "--trees"})),
                       {"--cross-check", "--force"});
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'");
  const std::string query_path = args.Require("--query");
  const std::string train_path = args.Require("--train");
  const int k = args.GetInt("--k", 2, {1, match::kMaxK});
  match::CheckK(k);
  const bool has_ratio = args.Has("--ratio");
  const double ratio = args.GetDouble("--ratio", 0.8, {0.0, 1.0});
  if (has_ratio) {
    match::Ratio::FromDouble(ratio);  // range check
    if (k < 2) throw InputError("--ratio needs --k 2 or more");
  }
  const bool cross_check = args.Flag("--cross-check");
  const std::string csv_path = args.Get("--csv", "");
  cli::FileClaims(args.Flag("--force")).Input("--query", query_path).Input("--train", train_path).Output("--csv", csv_path).Check();
  const int nfeatures = args.GetInt("--nfeatures", 1000, {1, 100000});

  match::MatcherOptions options;
  // --accel picks the accelerator (auto|board|sim) or none (off -> the --search software engine, bf or flann);
  // --backend auto|board|sim|bf|flann is its alias.
  options.accel = cli::AccelFrom(args);
  options.search = match::ParseSoftwareSearch(cli::SoftwareSearchFrom(args));
  options.quantize.scale = args.GetDouble("--scale", options.quantize.scale, {1e-6, 1e9});
  options.flann.checks = args.GetInt("--checks", options.flann.checks, {-1, 1000000});
  options.flann.kdtree_trees = args.GetInt("--trees", options.flann.kdtree_trees, {1, 64});
  if (args.Has("--lsh")) {
    const std::vector<int> lsh = args.GetIntList("--lsh", 3, {0, 64});
    options.flann.lsh_table_number = lsh[0];
    options.flann.lsh_key_size = lsh[1];
    options.flann.lsh_multi_probe_level = lsh[2];
  }

  const Features query = LoadFeatures(query_path, nfeatures);
  const Features train = LoadFeatures(train_path, nfeatures);
  if (query.descriptors.type() != train.descriptors.type() || query.descriptors.cols != train.descriptors.cols) {
    throw InputError("descriptors differ: " + query_path + " has " + cv::typeToString(query.descriptors.type()) + " x " +
                     std::to_string(query.descriptors.cols) + ", " + train_path + " has " +
                     cv::typeToString(train.descriptors.type()) + " x " + std::to_string(train.descriptors.cols));
  }
  const bool is_float = query.descriptors.type() == CV_32FC1;
  const std::string norm = args.GetChoice("--norm", {"hamming", "l2", "l2sqr"}, is_float ? "l2sqr" : "hamming");
  options.norm = norm == "hamming" ? cv::NORM_HAMMING : norm == "l2" ? cv::NORM_L2 : cv::NORM_L2SQR;
  if (is_float && options.norm == cv::NORM_HAMMING) throw InputError("--norm hamming needs binary (CV_8UC1) descriptors");
  options.Check();

  const auto t0 = std::chrono::steady_clock::now();
  auto matcher = match::Matcher::Create(options);
  matcher->add(std::vector<cv::Mat>{train.descriptors});
  matcher->train();
  std::vector<std::vector<cv::DMatch>> knn;
  matcher->knnMatch(query.descriptors, knn, k);
  const auto t1 = std::chrono::steady_clock::now();

  std::vector<cv::DMatch> kept;
  const bool filtered = has_ratio || cross_check;
  if (filtered) {
    if (has_ratio) {
      kept = match::RatioTest(knn, static_cast<float>(ratio));
    } else {
      for (const auto& list : knn) {
        if (!list.empty()) kept.push_back(list[0]);
      }
    }
    if (cross_check) {
      // The backward search on the same matcher: one engine, one accelerator for both directions.
      matcher->clear();
      matcher->add(std::vector<cv::Mat>{query.descriptors});
      std::vector<std::vector<cv::DMatch>> back;
      matcher->knnMatch(train.descriptors, back, 1);
      std::vector<std::vector<cv::DMatch>> best(knn.size());
      for (const cv::DMatch& m : kept) best[m.queryIdx] = {m};
      kept = match::CrossCheck(best, back);
    }
  }
  const double ms = std::chrono::duration<double, std::milli>(t1 - t0).count();
  size_t total = 0;
  for (const auto& list : knn) total += list.size();
  std::cout << "query " << query_path << ": " << query.descriptors.rows << " descriptors; train " << train_path << ": "
            << train.descriptors.rows << " descriptors (" << cv::typeToString(query.descriptors.type()) << " x "
            << query.descriptors.cols << ")\n"
            << "backend " << matcher->ActiveBackend() << ", k " << k << ": " << total << " neighbours in " << ms
            << " ms (host wall time, train + search)\n";
  if (filtered) {
    std::cout << "kept " << kept.size() << " matches" << (has_ratio ? " (ratio " + std::to_string(ratio) + ")" : "")
              << (cross_check ? " (cross-check)" : "") << "\n";
  }

  if (!csv_path.empty()) {
    WriteFileAtomically(csv_path, [&](std::ostream& csv) {
      csv << "query,rank,train,distance\n";
      if (filtered) {
        for (const cv::DMatch& m : kept) csv << m.queryIdx << ",0," << m.trainIdx << "," << m.distance << "\n";
      } else {
        for (const auto& list : knn) {
          for (size_t r = 0; r < list.size(); ++r) {
            csv << list[r].queryIdx << "," << r << "," << list[r].trainIdx << "," << list[r].distance << "\n";
          }
        }
      }
    });
    std::cout << "wrote " << csv_path << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace covis

COVIS_CLI_COMMAND("match", "k-NN descriptor matching of two images or feature files (bf, flann, fabric)",
                  covis::RunMatchCommand);
