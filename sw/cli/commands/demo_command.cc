// `covis demo`: README command one (scripts/demo runs it).
#include <iostream>
#include <string>

#include "sw/cli/accel_option.h"
#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"
#include "sw/pipeline/demo.h"

namespace covis::pipeline {
namespace {

constexpr const char* kUsage =
    "usage: covis demo [--out DIR] [--force] [--frames N] [--size WxH] [--seed S] [--accel sim|board|off]\n"
    "Renders the project's own synthetic sequence (a textured room seen along a known path, no download), runs\n"
    "monocular SfM on it with the kernels on the accelerators' Verilator twin, compares every hardware result with\n"
    "the golden software on every frame (exit 1 and a FAIL line naming the kernel and the first difference if one\n"
    "differs), and writes a report folder:\n"
    "  DIR/demo.md          what ran where, cosimulation counts, fabric cycles, ATE, the per-stage table\n"
    "  DIR/stages.{csv,json,png}  per-stage mean per frame: software path (host CPU) and accelerated path\n"
    "                       (detection and matching in simulated fabric time at 150 MHz, the rest host CPU)\n"
    "  DIR/trajectory.png   estimate (Sim(3)-aligned) against the ground truth; DIR/trajectory.{tum,kitti}\n"
    "  DIR/matches.png      frame 0 against frame N/10: hardware matches after the ratio test\n"
    "  DIR/map.ply          the sparse map; DIR/report.txt, DIR/frames.csv; DIR/sequence/ the rendered frames\n"
    "Options:\n"
    "  --out DIR            report folder (default covis-demo); refuses a non-empty one without --force; written\n"
    "                       as DIR.partial-PID and renamed to DIR once complete (DIR/covis-manifest.txt last), so\n"
    "                       an interrupted run leaves DIR as it was; --force replaces only a covis report folder\n"
    "  --frames N           frames to render and track (default 30, 10..2000)\n"
    "  --size WxH           frame size (default 640x480)\n"
    "  --seed S             scene and texture seed (default 3)\n"
    "  --accel sim|board|off  sim (default): the twin; board: a Zynq with the bitstream; off: software only,\n"
    "                       nothing to check\n"
    "  --accel-timeout-ms N, --reset-gpio CHIP:LINE, --uio-root DIR   as for every kernel command (covis info)\n"
    "  --detector auto|orb|fast  hardware of the detector: orb = the ORB accelerator (whole ORB on the fabric),\n"
    "                       fast = the FAST IP on every pyramid level (the rest of ORB in software), auto\n"
    "                       (default) = orb when it runs here, else fast; demo.md says which ran\n"
    "  --quiet              no progress lines\n"
    "A FAST-only check (golden == HLS == RTL on one generated image) is `covis demo-fast`.\n";

int Run(const std::vector<std::string>& argv) {
  for (const auto& a : argv) {
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
  }
  const cli::Args args(argv, cli::WithAccelOptions({"--out", "--frames", "--size", "--seed", "--detector"}), {"--force", "--quiet"});
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'\n" + kUsage);
  DemoOptions o;
  o.out = args.Get("--out", o.out.string());
  o.force = args.Flag("--force");
  o.frames = args.GetInt("--frames", o.frames, {10, 2000});
  const cli::Size2 size = args.GetSize("--size", {o.width, o.height}, {120, 2048});
  o.width = size.width;
  o.height = size.height;
  const int seed = args.GetInt("--seed", static_cast<int>(o.seed), cli::kSeedRange);
  o.seed = static_cast<uint64_t>(seed);
  const bool accel_given = args.Has("--accel") || args.Has("--backend");
  const accel::Backend fallback = o.accel.backend;
  o.accel = cli::AccelFrom(args);
  if (!accel_given) o.accel.backend = fallback;  // the demo's default is the twin, not auto
  o.progress = !args.Flag("--quiet");
  o.detector = ParseDetectorHardware(args.Get("--detector", "auto"));

  DemoReport r;
  try {
    r = RunDemo(o);
  } catch (const CosimMismatch& e) {
    std::cout << "FAIL: the hardware and the golden software disagree: " << e.what() << "\n";
    return 1;
  }
  std::cout << FormatDemoSummary(r) << "\nreport folder: " << r.out.string() << "\n";
  if (r.cosimulated) {
    std::cout << "PASS: every hardware result equalled the golden software (" << r.orb.calls << " ORB calls, "
              << r.matcher.calls << " matcher searches)\n";
  }
  return r.sfm.failed ? 1 : 0;
}

}  // namespace

COVIS_CLI_COMMAND("demo", "the main demo: synthetic sequence -> SfM with the kernels on the twin, cosim-checked, report folder",
                  Run);

}  // namespace covis::pipeline
