// `covis cosim match`: the options of the matcher's golden == HLS == RTL check (match_cosim.h).
#include <iostream>
#include <string>
#include <vector>

#include "sw/cli/cosim_registry.h"
#include "sw/cli/args.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/cosim/match_cosim.h"
#include "sw/match/knn_types.h"

namespace covis::cosim {
namespace {

constexpr const char* kUsage =
    "usage: covis cosim match [--data DIR] [--k K] [--features N] [--backpressure SEED] [--no-shot]\n"
    "Exact k-NN on real descriptors with the golden model (sw/match), the HLS C-sim (hls/match) and the RTL\n"
    "(hw/ip/match on the Verilator twin), and prints per search: queries, train rows, golden=HLS=RTL, twin cycles\n"
    "(host clocks from the first register write to the last read, transfers included) and that time at 150 MHz.\n"
    "Searches: cv::ORB (N features) of graf1 against graf2..6 and of 19 consecutive pairs of 20 evenly spaced\n"
    "KITTI frames (Hamming, k = K); SHOT352 of the PCL tutorial (clorox scene against the milk model, quantised\n"
    "at scale 384, squared L2, k = 1). Exit code 1 on any mismatch.\n"
    "  --data DIR           data folder (default: $COVIS_DATA_DIR or the configured ../shared/data)\n"
    "  --k K                neighbours for ORB, 1..4 (default 2)\n"
    "  --features N         ORB features per image (default 1000)\n"
    "  --backpressure SEED  stream with seeded random TVALID gaps (25%) and TREADY back-pressure (30%)\n"
    "  --no-shot            skip the SHOT352 search (its twin run takes minutes)\n";

int RunMatchCosimCommand(const std::vector<std::string>& argv) {
  const cli::Args args(argv, {"--data", "--k", "--features", "--backpressure"}, {"--help", "--no-shot"});
  if (args.Flag("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'\n" + kUsage);
  MatchCosimOptions options;
  options.data = args.Get("--data", DataDir().string());
  options.k = args.GetInt("--k", options.k, {1, match::kMaxK});
  options.features = args.GetInt("--features", options.features, {1, 100000});
  if (args.Has("--backpressure")) options.backpressure = static_cast<uint64_t>(args.GetInt("--backpressure", 1, cli::kSeedRange));
  options.shot = !args.Flag("--no-shot");
  return RunMatchCosim(options) ? 1 : 0;
}

}  // namespace
}  // namespace covis::cosim

COVIS_COSIM_KERNEL("match", "matcher: golden == HLS == RTL on real ORB and SHOT352 descriptors",
                   covis::cosim::RunMatchCosimCommand);
