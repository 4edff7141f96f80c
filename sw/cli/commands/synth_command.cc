// covis synth: the project's own RGB-D sequence with ground truth (no download needed).
#include <iostream>

#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"
#include "sw/synth/synth_sequence.h"

namespace covis::synth {
namespace {

int Run(const std::vector<std::string>& argv) {
  for (const auto& a : argv) {
    if (a == "--help" || a == "-h") {
      std::cout << "usage: covis synth --out DIR [--frames N] [--seed S] [--width W --height H] [--force]\n"
                   "  renders a procedurally textured room along a known path: rgb/, gray/, depth/ (16-bit, m*5000),\n"
                   "  rgb.txt, depth.txt, gray.txt, groundtruth.txt (TUM), calibration.yaml; deterministic from --seed\n"
                   "  defaults: 120 frames, seed 1, 640x480, fx=fy=525, 30 fps\n"
                   "  DIR is written as DIR.partial-PID and renamed once complete (covis-manifest.txt last); --force\n"
                   "  replaces a sequence covis wrote there, and refuses a folder holding other files\n";
      return 0;
    }
  }
  cli::Args args(argv, {"--out", "--frames", "--seed", "--width", "--height"}, {"--force"});
  SynthOptions o;
  o.frames = args.GetInt("--frames", o.frames, {2, 100000});
  const int seed = args.GetInt("--seed", 1, cli::kSeedRange);
  o.seed = static_cast<uint64_t>(seed);
  o.intrinsics.width = args.GetInt("--width", 640, {16, 8192});
  o.intrinsics.height = args.GetInt("--height", 480, {16, 8192});
  o.intrinsics.cx = (o.intrinsics.width - 1) / 2.0;
  o.intrinsics.cy = (o.intrinsics.height - 1) / 2.0;
  o.intrinsics.fx = o.intrinsics.fy = 525.0 * o.intrinsics.width / 640.0;
  o.force = args.Flag("--force");
  const std::string out = args.Require("--out");
  WriteSynthSequence(out, o);
  std::cout << "wrote " << o.frames << " frames to " << out << "\n";
  return 0;
}

}  // namespace
COVIS_CLI_COMMAND("synth", "render the synthetic RGB-D sequence with ground truth (TUM layout)", Run);
}  // namespace covis::synth
