// covis eval ate|rpe: the TUM benchmark's trajectory metrics on TUM or KITTI pose files.
#include <iomanip>
#include <iostream>

#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"
#include "sw/eval/metrics.h"

namespace covis::eval {
namespace {

constexpr const char* kUsage =
    "usage: covis eval ate|rpe --est FILE --ref FILE [options]\n"
    "  FILE is TUM (stamp tx ty tz qx qy qz qw) or KITTI (3x4 per line; times.txt beside it gives the stamps;\n"
    "  without one, both files must be KITTI with as many poses, paired frame by frame, and --delta is in frames)\n"
    "  --align se3|sim3      ATE alignment: rigid Horn/SVD (TUM definition, default) or Sim(3) Umeyama (monocular)\n"
    "  --delta S             RPE time delta in seconds (default 1.0)\n"
    "  --max-dt S            association tolerance |t_est - t_ref| (default 0.02)\n"
    "  --est-times FILE      stamps for a KITTI estimate; --ref-times FILE likewise for the reference\n"
    "  rpe with --align sim3 scales the estimate's relative translations by the Sim(3) ATE scale first\n";

int Run(const std::vector<std::string>& argv) {
  for (const auto& a : argv) {
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    }
  }
  cli::Args args(argv, {"--est", "--ref", "--align", "--delta", "--max-dt", "--est-times", "--ref-times"}, {});
  if (args.Positional().size() != 1 || (args.Positional()[0] != "ate" && args.Positional()[0] != "rpe")) {
    throw InputError(std::string("expected 'ate' or 'rpe'\n") + kUsage);
  }
  const TrajectoryFile est_file = ReadTrajectoryFile(args.Require("--est"), args.Get("--est-times", ""));
  const TrajectoryFile ref_file = ReadTrajectoryFile(args.Require("--ref"), args.Get("--ref-times", ""));
  CheckAssociable(est_file, ref_file);
  const Trajectory& est = est_file.poses;
  const Trajectory& ref = ref_file.poses;
  AteOptions ate_options;
  ate_options.align = args.GetChoice("--align", {"se3", "sim3"}, "se3") == "sim3" ? AlignmentKind::kSim3 : AlignmentKind::kSe3;
  ate_options.max_time_difference = args.GetDouble("--max-dt", 0.02, {1e-6, 1e6});
  std::cout << std::fixed;
  if (args.Positional()[0] == "ate") {
    const AteResult ate = ComputeAte(est, ref, ate_options);
    std::cout << "pairs " << ate.pairs << "\n"
              << std::setprecision(6) << "ate_rmse_m " << ate.translation.rmse << "\n"
              << "ate_mean_m " << ate.translation.mean << "\nate_median_m " << ate.translation.median
              << "\nate_max_m " << ate.translation.max << "\n";
    if (ate_options.align == AlignmentKind::kSim3) std::cout << "sim3_scale " << ate.alignment.scale << "\n";
    return 0;
  }
  RpeOptions rpe_options;
  rpe_options.delta = args.GetDouble("--delta", 1.0, {1e-6, 1e9});
  if (ate_options.align == AlignmentKind::kSim3) rpe_options.scale = ComputeAte(est, ref, ate_options).alignment.scale;
  const RpeResult rpe = ComputeRpe(est, ref, rpe_options);
  std::cout << "pairs " << rpe.pairs << "\n"
            << std::setprecision(6) << "rpe_trans_rmse_m " << rpe.translation.rmse << "\nrpe_trans_mean_m "
            << rpe.translation.mean << "\nrpe_rot_rmse_deg " << rpe.rotation.rmse << "\nrpe_rot_mean_deg "
            << rpe.rotation.mean << "\n";
  return 0;
}

}  // namespace
COVIS_CLI_COMMAND("eval", "trajectory metrics (TUM ATE / RPE) on TUM or KITTI pose files", Run);
}  // namespace covis::eval
