// covis slam: RGB-D SLAM over a TUM-style folder, with its trajectory, pose graph, maps and per-stage table.
#include <iostream>
#include <sstream>
#include <vector>

#include "sw/cli/accel_option.h"
#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"
#include "sw/slam/run.h"

namespace covis::slam {
namespace {

constexpr const char* kHelp =
    "usage: covis slam --data DIR --out OUT [options]\n"
    "  --data DIR                 TUM-style RGB-D folder: associations.txt (t_rgb rgb t_depth depth), or rgb.txt and\n"
    "                             depth.txt (associated by stamp within 0.02 s); groundtruth.txt beside them is used\n"
    "                             for the ATE/RPE in the report\n"
    "  --out OUT                  writes trajectory.tum, pose_graph.g2o, map.ply, map.bt, stages.csv, stages.json,\n"
    "                             stages.png, trajectory.png, frames.csv, report.txt, covis-manifest.txt (last;\n"
    "                             refuses a non-empty OUT without --force); written as OUT.partial-PID and renamed\n"
    "                             to OUT once complete, so an interrupted run leaves OUT as it was\n"
    "  --depth-scale S            stored depth / S = metres (default 5000, TUM; 7-Scenes: 1000)\n"
    "  --color-intrinsics K       fx,fy,cx,cy[,width,height] of the colour camera (default 525,525,319.5,239.5,640,480)\n"
    "  --depth-intrinsics K       the depth camera's (default: the colour camera's, i.e. depth registered to colour);\n"
    "                             when they differ, depth is mapped into the colour camera through the depth camera\n"
    "                             (both optical centres assumed at one point unless --color-from-depth is given)\n"
    "  --color-from-depth T       tx,ty,tz in metres: the colour camera's centre in the depth camera frame is -T\n"
    "                             (x_color = x_depth + T; default 0,0,0)\n"
    "  --depth-range MIN,MAX      valid depth in metres (default 0.3,5)\n"
    "  --first N, --frames N      skip N frames / stop after N frames\n"
    "  --features N               ORB features per frame (default 1000)\n"
    "  --inlier-threshold M       RANSAC inlier distance in metres (default 0.03)\n"
    "  --loop-candidates N        older keyframes sampled as loop-closure candidates per search (default 3)\n"
    "  --loop-search keyframes|frames  search loops when a keyframe is made (default) or on every frame\n"
    "  --refine noise|none        refine RANSAC's motion by noise-weighted least squares (default noise)\n"
    "  --seed N                   seed of the RANSAC sampler and the loop-candidate sampling (default 1)\n"
    "  --map-voxel M              map.ply voxel size in metres (default 0.01)\n"
    "  --octomap-resolution M     map.bt leaf size in metres (default 0.05)\n"
    "  --no-software-path         with an accelerated --accel: do not also run the software path\n"
    "  --force                    replace the covis run in a non-empty OUT (an OUT holding other files is refused)\n"
    "  --quiet                    no progress lines\n";

// Comma-separated numbers, `count` of them, each in `range`; `form` spells them for the message ("MIN,MAX").
std::vector<double> ParseNumbers(const std::string& text, std::size_t count, cli::Range<double> range,
                                 const std::string& option, const std::string& form) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) items.push_back(item);
  if (!text.empty() && text.back() == ',') items.push_back("");
  if (items.size() != count) throw InputError("option " + option + " expects " + form + ", got '" + text + "'");
  std::vector<double> values;
  for (const std::string& item : items) values.push_back(cli::ParseDouble(item, range, "option " + option));
  return values;
}

RunOptions Parse(const cli::Args& args) {
  RunOptions o;
  o.data = args.Require("--data");
  o.out = args.Require("--out");
  o.force = args.Flag("--force");
  o.progress_every = args.Flag("--quiet") ? 0 : 50;
  o.compare_software = !args.Flag("--no-software-path");
  o.list.first_frame = args.GetInt("--first", 0, cli::kFrameCountRange);
  o.list.max_frames = args.GetInt("--frames", 0, cli::kFrameCountRange);
  SlamOptions& s = o.slam;
  s.front_end.accel = cli::AccelFrom(args);
  s.camera.depth_scale = args.GetDouble("--depth-scale", s.camera.depth_scale, {1e-3, 1e6});
  if (args.Has("--color-intrinsics")) s.camera.color = ParseIntrinsics(args.Get("--color-intrinsics", ""), "--color-intrinsics");
  s.camera.depth = args.Has("--depth-intrinsics") ? ParseIntrinsics(args.Get("--depth-intrinsics", ""), "--depth-intrinsics")
                                                  : s.camera.color;
  if (args.Has("--color-from-depth")) {
    const std::vector<double> t = ParseNumbers(args.Get("--color-from-depth", ""), 3, {-100.0, 100.0}, "--color-from-depth", "tx,ty,tz");
    s.camera.color_from_depth.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  }
  if (args.Has("--depth-range")) {
    const std::vector<double> range = ParseNumbers(args.Get("--depth-range", ""), 2, {0.0, 1000.0}, "--depth-range", "MIN,MAX");
    s.camera.min_depth = range[0];
    s.camera.max_depth = range[1];
  }
  s.front_end.features = args.GetInt("--features", s.front_end.features, {1, 100000});
  s.registration.ransac.inlier_threshold = args.GetDouble("--inlier-threshold", s.registration.ransac.inlier_threshold, {1e-5, 10.0});
  s.loops.count = args.GetInt("--loop-candidates", s.loops.count, {0, 1000});
  s.loop_search = args.GetChoice("--loop-search", {"keyframes", "frames"}, "keyframes") == "keyframes"
                      ? SlamOptions::LoopSearch::kKeyframes
                      : SlamOptions::LoopSearch::kEveryFrame;
  s.registration.refine = args.GetChoice("--refine", {"noise", "none"}, "noise") == "noise";
  if (args.Has("--seed")) {
    const int seed = args.GetInt("--seed", 1, cli::kSeedRange);
    s.seed = s.registration.ransac.seed = static_cast<uint64_t>(seed);
  }
  s.map.voxel = args.GetDouble("--map-voxel", s.map.voxel, {1e-4, 100.0});
  s.map.octomap_resolution = args.GetDouble("--octomap-resolution", s.map.octomap_resolution, {1e-3, 100.0});
  return o;
}

const std::set<std::string> kOptions = cli::WithAccelOptions(
    {"--data", "--out", "--depth-scale", "--color-intrinsics", "--depth-intrinsics", "--color-from-depth", "--depth-range",
     "--first", "--frames", "--features", "--inlier-threshold", "--loop-candidates", "--loop-search", "--refine", "--seed", "--map-voxel",
     "--octomap-resolution"});

int RunSlamCommand(const std::vector<std::string>& argv) {
  for (const std::string& a : argv) {
    if (a == "--help" || a == "-h") {
      std::cout << kHelp << cli::AccelUsage()
                << "exit status 3 when tracking was lost on any frame (report.txt lists them)\n";
      return 0;
    }
  }
  const cli::Args args(argv, kOptions, {"--force", "--quiet", "--no-software-path"});
  if (!args.Positional().empty()) throw InputError("unexpected argument " + args.Positional()[0]);
  const RunOptions options = Parse(args);
  cli::FileClaims(options.force).Input("--data", options.data).OutputDir("--out", options.out).Check();
  const RunReport report = RunSlam(options);
  std::cout << FormatReport(report) << "outputs in " << options.out.string() << "\n";
  return report.lost > 0 ? 3 : 0;
}

}  // namespace
COVIS_CLI_COMMAND("slam", "RGB-D SLAM on a TUM-style folder (trajectory, pose graph, maps, per-stage table)", RunSlamCommand);
}  // namespace covis::slam
