// covis orb: ORB keypoints and descriptors of one image, optionally drawn and/or saved for OpenCV.
#include <chrono>
#include <filesystem>
#include <iostream>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sw/cli/accel_option.h"
#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/orb/orb.h"
#include "sw/orb/orb_features_io.h"

namespace covis {
namespace {

constexpr const char* kUsage =
    "usage: covis orb --image FILE [--nfeatures N] [--fast-threshold T] [--nlevels L]\n"
    "                 [--accel auto|board|sim|off] [--out overlay.png] [--save features.yml.gz] [--force]\n"
    "\n"
    "ORB keypoints and 256-bit descriptors of FILE (colour is converted to grey as cv::ORB does). With --accel sim\n"
    "the two ORB IPs run in the Verilator twin of the PL and the simulated fabric time of every phase is printed;\n"
    "the result is bit-identical to the software golden model whichever backend runs.\n"
    "  --nfeatures N       features to keep over all levels (default 500)\n"
    "  --fast-threshold T  FAST threshold 0..255 (default 20)\n"
    "  --nlevels L         pyramid levels 1..8 (default 8; scale factor 1.2)\n"
    "  --out F             draw the keypoints (size and angle) over the image into F\n"
    "  --save F            write keypoints and descriptors with cv::FileStorage under the names 'keypoints' and\n"
    "                      'descriptors' (.yml, .yml.gz, .xml, .json); read back with cv::read\n"
    "  --force             overwrite existing --out / --save files\n";

int RunOrbCommand(const std::vector<std::string>& argv) {
  for (const auto& a : argv) {
    if (a == "--help" || a == "-h") {
      std::cout << kUsage << cli::AccelUsage();
      return 0;
    }
  }
  const cli::Args args(argv,
                       cli::WithAccelOptions({"--image", "--nfeatures", "--fast-threshold", "--nlevels", "--out", "--save"}),
                       {"--force"});
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'");
  const std::string image_path = args.Require("--image");
  OrbOptions options;
  options.nfeatures = args.GetInt("--nfeatures", options.nfeatures, {1, 1000000});
  options.fast_threshold = args.GetInt("--fast-threshold", options.fast_threshold, {0, 255});
  options.nlevels = args.GetInt("--nlevels", options.nlevels, {1, kOrbMaxLevels});
  options.accel = cli::AccelFrom(args);
  options.Check();
  const bool force = args.Flag("--force");
  const std::string out_path = args.Get("--out", "");
  const std::string save_path = args.Get("--save", "");
  cli::FileClaims(force).Input("--image", image_path).Output("--out", out_path).Output("--save", save_path).Check();

  const cv::Mat gray = LoadGray8(image_path);
  // Before the backend is chosen (and logged), so that a too small image gets its one error line alone.
  for (const cv::Size& level : OrbLevelSizes(gray.size(), options)) {
    if (level.width < 1 || level.height < 1) {
      throw InputError(image_path + ": " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                       " is too small for " + std::to_string(options.nlevels) + " pyramid levels (see --nlevels)");
    }
  }
  const cv::Ptr<Orb> orb = Orb::create(options);
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  const auto start = std::chrono::steady_clock::now();
  orb->detectAndCompute(gray, cv::noArray(), keypoints, descriptors);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

  std::vector<int> per_level(options.nlevels, 0);
  for (const auto& kp : keypoints) per_level[kp.octave]++;
  std::cout << image_path << ": " << gray.cols << "x" << gray.rows << ", " << keypoints.size() << " keypoints ("
            << orb->backendName() << " backend, host wall time " << ms << " ms)\n  per level:";
  for (int n : per_level) std::cout << " " << n;
  std::cout << "\n";
  const AccelRunStats run = orb->last_run();
  if (run.ran_on_fabric() && run.clock_hz > 0) {
    std::cout << "  simulated fabric time: " << run.fabric_cycles << " cycles = " << run.fabric_seconds() * 1e3
              << " ms at " << run.clock_hz / 1e6 << " MHz (both IPs, transfers included)\n  cycles per phase:";
    for (const auto& [phase, cycles] : run.phases) {
      if (cycles > 0) std::cout << " " << phase << "=" << cycles;
    }
    std::cout << "\n";
  }

  if (!save_path.empty()) {
    WriteOrbFeatures(save_path, keypoints, descriptors, force);
    std::cout << "  saved keypoints and descriptors to " << save_path << "\n";
  }
  if (!out_path.empty()) {
    cv::Mat overlay;
    cv::drawKeypoints(gray, keypoints, overlay, cv::Scalar(0, 255, 0), cv::DrawMatchesFlags::DRAW_RICH_KEYPOINTS);
    WriteImageFile(out_path, overlay);
    std::cout << "  drew the overlay into " << out_path << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace covis

COVIS_CLI_COMMAND("orb", "ORB keypoints and descriptors of an image (overlay, OpenCV FileStorage output)",
                  covis::RunOrbCommand);
