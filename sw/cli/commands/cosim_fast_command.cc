// `covis cosim fast`: golden == HLS C-sim == RTL twin on the real images of a data folder, as a table.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "sw/cli/cosim_registry.h"
#include "sim/fast/fast_twin.h"
#include "sw/cli/args.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/core/real_images.h"
#include "sw/cosim/fast_report.h"
#include "sw/fast/fast9.h"

namespace covis::cosim {
namespace {

std::string Usage() {
  return
    "usage: covis cosim fast [--data DIR] [--threshold T] [--backpressure SEED] [--limit N]\n"
    "Runs FAST (golden sw/fast, HLS C-sim hls/fast, RTL hw/ip/fast on the Verilator twin) on every real image\n"
    "under DIR (oxford-graf/graf1-6, opencv-box/box*, kitti07-mini/image_0/*, rgbd-pair/1-2) and prints:\n"
    "image, size, corners, golden=HLS=RTL, cycles, cycles/pixel. Exit code 1 on any mismatch.\n"
    "  --data DIR           data folder (default: $COVIS_DATA_DIR or the configured ../shared/data)\n"
    "  --threshold T        FAST threshold 0..255 (default " + std::to_string(FastOptions{}.threshold) + ")\n"
    "  --backpressure SEED  stream with seeded random TVALID gaps (30%) and TREADY back-pressure (50%)\n"
    "  --limit N            only the first N images found\n";
}

int RunFastCosim(const std::vector<std::string>& argv) {
  const cli::Args args(argv, {"--data", "--threshold", "--backpressure", "--limit"}, {"--help"});
  if (args.Flag("--help")) {
    std::cout << Usage();
    return 0;
  }
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'\n" + Usage());
  const std::filesystem::path dir = args.Get("--data", DataDir().string());
  if (!std::filesystem::is_directory(dir)) throw InputError("--data " + dir.string() + ": not a directory");
  FastOptions fast;
  fast.threshold = args.GetInt("--threshold", fast.threshold, {0, 255});
  fast.Check();
  const int threshold = fast.threshold;
  const int limit = args.GetInt("--limit", 0, {0, 1000000});
  sim::TwinOptions options;
  if (args.Has("--backpressure")) {
    const int seed = args.GetInt("--backpressure", 1, cli::kSeedRange);
    options.valid_gap = 0.3;
    options.backpressure = 0.5;
    options.seed = static_cast<uint64_t>(seed);
  }

  std::vector<NamedImage> images = RealImages(dir);
  if (images.empty()) throw InputError("--data " + dir.string() + ": none of the FAST test images is there");
  if (limit > 0 && static_cast<size_t>(limit) < images.size()) images.resize(limit);

  std::cout << "FAST cosimulation, t = " << threshold << ", data " << dir.string()
            << (args.Has("--backpressure") ? ", seeded TVALID gaps 30% + TREADY back-pressure 50% (seed " +
                                                 std::to_string(options.seed) + ")"
                                           : ", no stalls")
            << "\n";
  FastCheckTable table(std::cout);
  sim::FastTwin twin(options);
  twin.CheckIdentity();
  for (const auto& e : images) {
    const cv::Mat gray = LoadGray8(e.path);
    table.Add(e.name, CheckFastOnImage(gray, static_cast<uint32_t>(threshold), &twin));
  }
  return table.Finish();
}

}  // namespace
}  // namespace covis::cosim

COVIS_COSIM_KERNEL("fast", "FAST-9 corners: golden == HLS == RTL on the real images", covis::cosim::RunFastCosim);
