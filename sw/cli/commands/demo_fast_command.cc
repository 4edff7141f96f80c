// `covis demo-fast`: FAST on a generated scene through golden, HLS C-sim and the RTL twin, printing the check table.
#include <chrono>
#include <iostream>
#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "regs/fast_regs.h"
#include "sim/fast/demo_scene.h"
#include "sim/fast/fast_twin.h"
#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/cosim/fast_report.h"
#include "sw/fast/fast9.h"

namespace covis::cosim {
namespace {

std::string Usage() {
  return
    "usage: covis demo-fast [--size WxH] [--threshold T] [--seed S] [--backpressure SEED] [--out overlay.png]\n"
    "                      [--force]\n"
    "Draws a scene (shapes on a shaded background, noise; no file needed), runs FAST-9 with NMS through the\n"
    "golden model, the HLS C-simulation and the RTL on the Verilator twin, and prints whether all three agree\n"
    "bit-exactly, with the twin's cycle count. Exit code 1 on a mismatch.\n"
    "  --size WxH           scene size (default 640x480; width at most the RTL's MAX_WIDTH)\n"
    "  --threshold T        FAST threshold 0..255 (default " + std::to_string(FastOptions{}.threshold) + ")\n"
    "  --seed S             scene seed (default 1)\n"
    "  --backpressure SEED  seeded random TVALID gaps (30%) and TREADY back-pressure (50%) on the twin's streams\n"
    "  --out FILE           write the scene with the corners drawn (PNG); an existing FILE needs --force\n"
    "  --force              overwrite an existing --out file\n"
    "The main demo (synthetic sequence through SfM with the kernels on the twin) is `covis demo`.\n";
}

int RunDemo(const std::vector<std::string>& argv) {
  const cli::Args args(argv, {"--size", "--threshold", "--seed", "--backpressure", "--out"}, {"--help", "--force"});
  if (args.Flag("--help")) {
    std::cout << Usage();
    return 0;
  }
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'\n" + Usage());
  const cli::Size2 given = args.GetSize("--size", {640, 480}, {16, static_cast<int>(regs::fast::kMaxHeight)});
  const cv::Size size(given.width, given.height);
  cli::FileClaims(args.Flag("--force")).Output("--out", args.Get("--out", "")).Check();
  FastOptions fast;
  fast.threshold = args.GetInt("--threshold", fast.threshold, {0, 255});
  fast.Check();
  const int threshold = fast.threshold;
  const int seed = args.GetInt("--seed", 1, cli::kSeedRange);
  sim::TwinOptions options;
  if (args.Has("--backpressure")) {
    options.valid_gap = 0.3;
    options.backpressure = 0.5;
    options.seed = static_cast<uint64_t>(args.GetInt("--backpressure", 1, cli::kSeedRange));
  }
  const cv::Mat scene = sim::DrawDemoScene(size, static_cast<uint64_t>(seed));

  sim::FastTwin twin(options);
  const uint32_t max_width = twin.CheckIdentity();
  if (static_cast<uint32_t>(size.width) > max_width || static_cast<uint32_t>(size.height) > regs::fast::kMaxHeight) {
    throw InputError("--size " + args.Get("--size", "") + ": the FAST RTL takes at most " + std::to_string(max_width) +
                     "x" + std::to_string(regs::fast::kMaxHeight));
  }
  std::cout << "covis demo-fast: FAST-9/16 + 3x3 NMS, t = " << threshold << ", generated scene " << size.width << "x"
            << size.height << " (seed " << seed << ")"
            << (args.Has("--backpressure") ? ", twin streams with seeded gaps and back-pressure" : "") << "\n"
            << "golden = sw/fast (equal to cv::FAST), HLS = hls/fast C-simulation, RTL = hw/ip/fast on the "
               "Verilator twin (AXI4-Lite + AXI4-Stream only)\n\n";
  const auto t0 = std::chrono::steady_clock::now();
  const FastCheck check = CheckFastOnImage(scene, static_cast<uint32_t>(threshold), &twin);
  const double host_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  FastCheckTable table(std::cout);
  table.Add("demo-scene", check);
  const int rc = table.Finish();
  std::cout << "corners: golden " << check.golden_corners << ", HLS " << check.hls_corners << ", RTL "
            << check.rtl_corners << "; host CPU wall time of the three runs: " << host_s << " s\n";

  if (args.Has("--out")) {
    cv::Mat overlay;
    cv::cvtColor(scene, overlay, cv::COLOR_GRAY2BGR);
    for (const auto& c : DetectFast9(scene, fast)) cv::circle(overlay, {c.x, c.y}, 3, {0, 0, 255}, 1);
    const std::string out = args.Get("--out", "");
    WriteImageFile(out, overlay);
    std::cout << "overlay written to " << out << "\n";
  }
  std::cout << (rc == 0 ? "PASS: golden, HLS and RTL agree bit-exactly\n" : "FAIL: the models disagree\n");
  return rc;
}

}  // namespace
}  // namespace covis::cosim

COVIS_CLI_COMMAND("demo-fast", "FAST on a generated scene through golden, HLS and the RTL twin (check table)",
                  covis::cosim::RunDemo);
