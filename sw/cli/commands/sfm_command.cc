// covis sfm / covis bench sfm: the monocular pipeline over a sequence, with its per-stage table.
#include <iostream>

#include "sw/cli/accel_option.h"
#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"
#include "sw/sfm/run.h"

namespace covis::sfm {
namespace {

constexpr const char* kOptionsHelp =
    "  --data SRC            KITTI sequence folder (image_0/, calib.txt, times.txt, poses.txt), TUM folder with\n"
    "                        rgb.txt, image folder, video file or camera:N\n"
    "  --calib FILE          KITTI calib.txt or OpenCV YAML (camera_matrix, distortion_coefficients); default: found with the data\n"
    "  (--accel: where covis::Orb and covis::Matcher run; sim = the Verilator twin, which also runs the software path\n"
    "   on the same frames for the per-stage table's software column and a pose-by-pose comparison)\n"
    "  --frames N            stop after N frames\n"
    "  --features N          ORB features per frame (default 2000)\n"
    "  --essential five-point|fundamental   initial two-view route (default five-point)\n"
    "  --triangulation optimal|linear       (default optimal: Hartley-Zisserman correction, then DLT)\n"
    "  --ba-window N         keyframes in the sliding bundle-adjustment window (default 6)\n"
    "  --no-reinit           stop after a loss instead of re-initialising a new map segment\n"
    "  --no-software-path    with an accelerated --accel: do not also run the software path\n";

FrontEndBackend FromAccel(accel::Backend b) {
  switch (b) {
    case accel::Backend::kAuto: return FrontEndBackend::kAuto;
    case accel::Backend::kBoard: return FrontEndBackend::kBoard;
    case accel::Backend::kSim: return FrontEndBackend::kSim;
    case accel::Backend::kOff: return FrontEndBackend::kOff;
  }
  return FrontEndBackend::kOff;
}

RunOptions Parse(const cli::Args& args) {
  RunOptions o;
  o.data = args.Require("--data");
  o.calibration = args.Get("--calib", "");
  o.vo.front_end.accel = cli::AccelFrom(args);
  o.vo.front_end.backend = FromAccel(o.vo.front_end.accel.backend);  // the board / twin settings of the front end's matcher
  o.compare_software = !args.Flag("--no-software-path");
  o.max_frames = args.GetInt("--frames", 0, cli::kFrameCountRange);
  o.vo.front_end.num_features = args.GetInt("--features", o.vo.front_end.num_features, {1, 100000});
  o.vo.two_view.essential = args.GetChoice("--essential", {"five-point", "fundamental"}, "five-point") == "five-point"
                                ? geometry::EssentialMethod::kFivePoint
                                : geometry::EssentialMethod::kFromFundamental;
  o.vo.two_view.triangulation = args.GetChoice("--triangulation", {"optimal", "linear"}, "optimal") == "optimal"
                                    ? geometry::TriangulationMethod::kOptimal
                                    : geometry::TriangulationMethod::kLinear;
  o.vo.window_keyframes = args.GetInt("--ba-window", o.vo.window_keyframes, {2, 100});
  o.vo.reinitialise = !args.Flag("--no-reinit");
  o.progress = !args.Flag("--quiet");
  return o;
}

bool WantsHelp(const std::vector<std::string>& argv) {
  for (const auto& a : argv) {
    if (a == "--help" || a == "-h") return true;
  }
  return false;
}

const std::set<std::string> kOptions = cli::WithAccelOptions({"--data", "--calib", "--out", "--frames", "--features",
                                                               "--essential", "--triangulation", "--ba-window"});

int RunSfmCommand(const std::vector<std::string>& argv) {
  if (WantsHelp(argv)) {
    std::cout << "usage: covis sfm --data SRC --out DIR [options]\n" << kOptionsHelp << cli::AccelUsage()
              << "  --out DIR             writes trajectory.tum, trajectory.kitti, map.ply, stages.csv, stages.json,\n"
                 "                        stages.png, trajectory.png, frames.csv, report.txt and covis-manifest.txt (last);\n"
                 "                        the run is written into DIR.partial-PID and renamed to DIR once complete, so an\n"
                 "                        interrupted run leaves DIR as it was (Ctrl-C also leaves DIR.partial-PID: delete it)\n"
                 "  --force               replace the covis run in a non-empty DIR (a DIR holding other files is refused)\n"
                 "  --colmap              also write DIR/colmap/{cameras,images,points3D}.txt\n"
                 "  --quiet               no progress lines\n"
                 "exit status 3 when tracking was lost on any frame (the report says where)\n";
    return 0;
  }
  cli::Args args(argv, kOptions, {"--force", "--colmap", "--quiet", "--no-reinit", "--no-software-path"});
  if (!args.Positional().empty()) throw InputError("unexpected argument " + args.Positional()[0]);
  RunOptions o = Parse(args);
  o.out = args.Require("--out");
  o.force = args.Flag("--force");
  cli::FileClaims(o.force).Input("--data", o.data).Input("--calib", o.calibration).OutputDir("--out", o.out).Check();
  o.colmap = args.Flag("--colmap");
  const RunReport report = RunSfm(o);
  std::cout << FormatReport(report) << "outputs in " << o.out.string() << "\n";
  return report.lost > 0 || report.failed ? 3 : 0;
}

int RunBenchCommand(const std::vector<std::string>& argv) {
  if (WantsHelp(argv)) {
    std::cout << "usage: covis bench sfm --data SRC [--out DIR [--force]] [options]\n"
                 "  runs the pipeline and prints the per-stage table (mean per frame; software = host CPU time,\n"
                 "  accelerated = fabric time of detection and matching from the twin with --accel sim, the ARM-side\n"
                 "  stages in host CPU time; speed-up per stage)\n"
              << kOptionsHelp << cli::AccelUsage() << "  --out DIR             also write stages.csv, stages.json, stages.png and the run outputs\n";
    return 0;
  }
  cli::Args args(argv, kOptions, {"--force", "--quiet", "--no-reinit", "--no-software-path"});
  RunOptions o = Parse(args);
  o.out = args.Get("--out", "");
  o.force = args.Flag("--force");
  cli::FileClaims(o.force).Input("--data", o.data).Input("--calib", o.calibration).OutputDir("--out", o.out).Check();
  const RunReport report = RunSfm(o);
  std::cout << FormatReport(report);
  return report.lost > 0 || report.failed ? 3 : 0;
}

}  // namespace
COVIS_CLI_COMMAND("sfm", "monocular SfM / visual odometry on a sequence (trajectory, map, per-stage table)", RunSfmCommand);
COVIS_CLI_BENCH("sfm", "per-stage table of the SfM pipeline on a sequence (--data DIR)", RunBenchCommand);
}  // namespace covis::sfm
