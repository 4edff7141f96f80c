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
#include "sw/cosim/fast_report.h"
#include "sw/fast/fast9.h"

namespace covis::cosim {
namespace {

std::string Usage() {
  return
    "usage: covis demo-fast [--size WxH] [--threshold T] [--seed S] [--backpressure SEED] [--out overlay.png]\n"
    "Draws a scene (shapes on a shaded background, noise; no file needed), runs FAST-9 with NMS through the\n"
    "golden model, the HLS C-simulation and the RTL on the Verilator twin, and prints whether all three agree\n"
    "bit-exactly, with the twin's cycle count. Exit code 1 on a mismatch.\n"
    "  --size WxH           scene size (default 640x480; width at most the RTL's MAX_WIDTH)\n"
    "  --threshold T        FAST threshold 0..255 (default " + std::to_string(FastOptions{}.threshold) + ")\n"
    "  --seed S             scene seed (default 1)\n"
    "  --backpressure SEED  seeded random TVALID gaps (30%) and TREADY back-pressure (50%) on the twin's streams\n"
    "  --out FILE           write the scene with the corners drawn (PNG)\n"
    "The main demo (synthetic sequence through SfM with the kernels on the twin) is `covis demo`.\n";
}

cv::Size ParseSize(const std::string& text) {
  const size_t x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    size_t used_w = 0, used_h = 0;
    const int w = std::stoi(text.substr(0, x), &used_w);
    const int h = std::stoi(text.substr(x + 1), &used_h);
    if (used_w != x || used_h != text.size() - x - 1) throw std::invalid_argument("junk");
    return {w, h};
  } catch (const std::exception&) {
    throw InputError("--size '" + text + "': expected WIDTHxHEIGHT, e.g. 640x480");
  }
}

int RunDemo(const std::vector<std::string>& argv) {
  const cli::Args args(argv, {"--size", "--threshold", "--seed", "--backpressure", "--out"}, {"--help"});
  if (args.Flag("--help")) {
    std::cout << Usage();
    return 0;
  }
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'\n" + Usage());
  const cv::Size size = ParseSize(args.Get("--size", "640x480"));
  FastOptions fast;
  fast.threshold = args.GetInt("--threshold", fast.threshold);
  fast.Check();
  const int threshold = fast.threshold;
  const int seed = args.GetInt("--seed", 1);
  sim::TwinOptions options;
  if (args.Has("--backpressure")) {
    options.valid_gap = 0.3;
    options.backpressure = 0.5;
    options.seed = static_cast<uint64_t>(args.GetInt("--backpressure", 1));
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
    if (!cv::imwrite(out, overlay)) throw InputError("--out " + out + ": cannot write the image");
    std::cout << "overlay written to " << out << "\n";
  }
  std::cout << (rc == 0 ? "PASS: golden, HLS and RTL agree bit-exactly\n" : "FAIL: the models disagree\n");
  return rc;
}

}  // namespace
}  // namespace covis::cosim

COVIS_CLI_COMMAND("demo-fast", "FAST on a generated scene through golden, HLS and the RTL twin (check table)",
                  covis::cosim::RunDemo);
