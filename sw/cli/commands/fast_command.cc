// covis fast: FAST-9/16 corners of one image on the accelerator (board or the PL twin) or in software, per the
// shared --accel option (FastDetector), with CSV and overlay output. The kernel-level HLS C-sim / RTL runs are
// `covis cosim fast`.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "sw/cli/accel_option.h"
#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/fast/fast9.h"
#include "sw/fast/fast_detector.h"
#include "sw/fast/fast_output.h"

namespace covis {
namespace {

std::string Usage() {
  return
    "usage: covis fast --image FILE [--threshold T] [--accel auto|board|sim|off] [--out OVERLAY.png]\n"
    "                  [--csv CORNERS.csv] [--force]\n"
    "\n"
    "FAST-9/16 corners with 3x3 non-maximum suppression, identical to cv::FAST(image, kps, T, true), whichever\n"
    "backend runs. With --accel sim the summary gives the simulated fabric cycles of the call (transfers included).\n"
    "The HLS C-simulation and the bare RTL are checked by `covis cosim fast`.\n"
    "\n"
    "  --image FILE     8-bit image (colour is converted to grey with BGR2GRAY; 16-bit images are refused)\n"
    "  --threshold T    0..255, default " + std::to_string(FastOptions{}.threshold) + "\n"
    "  --out FILE       overlay image (.png/.jpg) with a circle around each corner\n"
    "  --csv FILE       corners as CSV: header x,y,score, one corner per line, raster order\n"
    "  --force          overwrite existing output files (otherwise an existing file is an error)\n";
}

int RunFastCommand(const std::vector<std::string>& argv) {
  if (std::find_if(argv.begin(), argv.end(), [](const std::string& a) { return a == "--help" || a == "-h"; }) !=
      argv.end()) {
    std::cout << Usage() << cli::AccelUsage();
    return 0;
  }
  const cli::Args args(argv, cli::WithAccelOptions({"--image", "--threshold", "--out", "--csv"}), {"--force"});
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "' (see --help)");
  const std::string image_path = args.Require("--image");
  FastDetectorOptions options;
  options.fast.threshold = args.GetInt("--threshold", options.fast.threshold, {0, 255});
  options.accel = cli::AccelFrom(args);
  const std::unique_ptr<FastDetector> fast = FastDetector::Create(options);
  const std::string out_path = args.Get("--out", "");
  const std::string csv_path = args.Get("--csv", "");
  const bool force = args.Flag("--force");
  // Refuse bad output paths before any work is done.
  cli::FileClaims(force).Input("--image", image_path).Output("--out", out_path).Output("--csv", csv_path).Check();
  if (!out_path.empty()) CheckOutputPath(out_path, force);
  if (!csv_path.empty()) CheckOutputPath(csv_path, force);

  const cv::Mat gray = LoadGray8(image_path);
  const std::vector<FastCorner> corners = fast->Detect(gray);

  std::string detail;
  const AccelRunStats run = fast->last_run();
  if (run.clock_hz > 0) {
    char text[200];
    std::snprintf(text, sizeof(text),
                  ", %llu simulated fabric cycles (%.4f cycles/pixel; %.3f ms at %.0f MHz, transfers included)",
                  static_cast<unsigned long long>(run.fabric_cycles),
                  static_cast<double>(run.fabric_cycles) / gray.total(), run.fabric_seconds() * 1e3,
                  run.clock_hz / 1e6);
    detail = text;
  }
  std::cout << image_path << ": " << gray.cols << "x" << gray.rows << ", threshold " << options.fast.threshold
            << ", ran on " << run.backend << ": " << corners.size() << " corners" << detail << "\n";
  if (!csv_path.empty()) {
    WriteCornersCsv(corners, csv_path);
    std::cout << "corners written to " << csv_path << "\n";
  }
  if (!out_path.empty()) {
    WriteImage(DrawCornerOverlay(gray, corners), out_path);
    std::cout << "overlay written to " << out_path << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace covis

COVIS_CLI_COMMAND("fast", "FAST-9 corners of an image (--accel: board, PL twin or software)", covis::RunFastCommand);
