// covis recognize / covis bench recognize: correspondence grouping of a model in a scene, and its per-stage table
// for the software (FLANN) and accelerated (twin) search.
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>

#include "sw/cli/accel_option.h"
#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/atomic_file.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/recognize/recognition_report.h"
#include "sw/recognize/recognizer.h"

namespace covis {
namespace {

namespace fs = std::filesystem;

bool WantsHelp(const std::vector<std::string>& argv) {
  for (const auto& a : argv)
    if (a == "--help" || a == "-h") return true;
  return false;
}

const char* kPipelineHelp =
    "  --params tutorial|pcl-test  parameter set (default tutorial: sampling 0.01 / 0.03, SHOT 0.02, RF 0.015,\n"
    "                        Hough bin 0.01 threshold 5; pcl-test: PCL's unit test, 0.005 / 0.02, SHOT 0.015,\n"
    "                        Hough 0.03 / 10 or GC 0.001 / 25)\n"
    "  --grouping hough|gc   Hough 3-D voting on BOARD frames (default) or geometric consistency\n"
    "  --search flann|exact|accel  correspondence search: PCL KdTreeFLANN (default), covis::Matcher exact\n"
    "                        software on u8-quantised SHOT (bf is a synonym), or the match accelerator\n"
    "                        (covis::Matcher sim backend: the matcher driver on the PL twin)\n"
    "  --accel sim|board|auto|off  the shared accelerator option: sim / board = --search accel on the twin / the\n"
    "                        board; auto = the board when present, else the exact software search; off = the\n"
    "                        software search of --search (default flann). --backend is its alias (also bf|flann)\n"
    "  --accel-timeout-ms N, --reset-gpio CHIP:LINE, --uio-root DIR   as for every kernel command\n"
    "  --model-ss R --scene-ss R --descr-rad R --rf-rad R --cg-size R --cg-thresh N   override one parameter\n"
    "  --resolution          radii in units of the model's resolution instead of metres\n"
    "  --icp                 refine each instance with ICP (5 iterations, 5 mm)\n"
    "  --threads N           OpenMP threads for normals / SHOT / reference frames (default 0 = one per core)\n"
    "  --own-shot-searches   let PCL's SHOT estimate its reference frames with its own second kd-tree and searches\n"
    "                        (the default shares them with the descriptor; for A/B timing)\n";

// Radii and sizes in metres, or in cloud resolutions with --resolution: from a tenth of a millimetre (finer
// grids overflow PCL's voxel indices) to a kilometre.
constexpr cli::Range<double> kRadiusRange{1e-4, 1e3};
// OpenMP threads: each costs a stack, and tens of thousands crash libgomp.
constexpr int kMaxThreads = 256;

const std::set<std::string> kPipelineOptions = cli::WithAccelOptions({"--params", "--grouping", "--search", "--model-ss",
                                                                    "--scene-ss", "--descr-rad", "--rf-rad", "--cg-size",
                                                                    "--cg-thresh", "--threads"});

// --search and the shared --accel / --backend option -> the correspondence search backend name.
std::string SearchFrom(const cli::Args& args) {
  std::string search = args.GetChoice("--search", {"flann", "exact", "bf", "accel"}, "flann");
  if (search == "bf") search = "exact";
  const std::string backend = args.Get("--backend", "");
  if (backend == "bf" || backend == "flann") {
    const std::string wanted = backend == "bf" ? "exact" : "flann";
    if (args.Has("--search") && search != wanted) throw InputError("--backend " + backend + " contradicts --search " + search);
    search = wanted;
  }
  const accel::AccelOptions accel = cli::AccelFrom(args);
  if (!args.Has("--accel") && !args.Has("--backend")) return search == "accel" ? "accel:sim" : search;
  if (accel.backend == accel::Backend::kOff) {
    if (search == "accel") throw InputError("--search accel contradicts --accel off");
    return search;
  }
  if (args.Has("--search") && search != "accel") {
    throw InputError(std::string("--accel ") + accel::BackendName(accel.backend) + " contradicts --search " + search);
  }
  return std::string("accel:") + accel::BackendName(accel.backend);
}

RecognizerOptions ParsePipeline(const cli::Args& args) {
  const Grouping grouping = args.GetChoice("--grouping", {"hough", "gc"}, "hough") == "hough" ? Grouping::kHough
                                                                                               : Grouping::kGeometricConsistency;
  RecognizerOptions o = args.GetChoice("--params", {"tutorial", "pcl-test"}, "tutorial") == "tutorial"
                            ? RecognizerOptions::Tutorial()
                            : RecognizerOptions::PclUnitTest(grouping);
  o.grouping = grouping;
  if (grouping == Grouping::kGeometricConsistency && args.Get("--params", "tutorial") == "tutorial") {
    o.cg_size = 0.01;  // the tutorial's GC settings are its Hough ones
    o.cg_threshold = 5;
  }
  o.search = SearchFrom(args);
  o.model.sampling_radius = args.GetDouble("--model-ss", o.model.sampling_radius, kRadiusRange);
  o.scene.sampling_radius = args.GetDouble("--scene-ss", o.scene.sampling_radius, kRadiusRange);
  o.model.shot_radius = o.scene.shot_radius = args.GetDouble("--descr-rad", o.model.shot_radius, kRadiusRange);
  o.rf_radius = args.GetDouble("--rf-rad", o.rf_radius, kRadiusRange);
  o.cg_size = args.GetDouble("--cg-size", o.cg_size, kRadiusRange);
  o.cg_threshold = args.GetDouble("--cg-thresh", o.cg_threshold, {1.0, 1e6});
  o.model.threads = o.scene.threads = args.GetInt("--threads", 0, {0, kMaxThreads});
  o.use_cloud_resolution = args.Flag("--resolution");
  o.model.share_neighbourhoods = o.scene.share_neighbourhoods = !args.Flag("--own-shot-searches");
  o.icp = args.Flag("--icp");
  o.Check();
  return o;
}

std::string Summary(const RecognitionResult& r) {
  std::ostringstream o;
  o << "model " << r.model_points << " points -> " << r.model_keypoints << " keypoints; scene " << r.scene_points
    << " points -> " << r.scene_keypoints << " keypoints; " << r.correspondences << " correspondences (search "
    << r.search_backend << "); " << r.instances.size() << " instance(s)\n";
  for (std::size_t i = 0; i < r.instances.size(); ++i) {
    const auto& in = r.instances[i];
    o << "instance " << i << ": " << in.correspondences << " correspondences, rms " << in.rms << " m, rotation "
      << RotationAngle(in.R) * 180.0 / 3.14159265358979323846 << " deg and translation " << in.t.norm()
      << " m from the identity\n  R = [" << in.R.row(0) << "; " << in.R.row(1) << "; " << in.R.row(2)
      << "]\n  t = [" << in.t.transpose() << "]\n";
  }
  const StageTimes& t = r.times;
  o << "host CPU time [ms] (process, all threads): model normals " << t.model_normals << ", scene normals " << t.scene_normals << ", model sampling "
    << t.model_sampling << ", scene sampling " << t.scene_sampling << ", model SHOT " << t.model_descriptors
    << ", scene SHOT " << t.scene_descriptors << ", search " << t.search << ", clustering " << t.clustering
    << " (reference frames " << t.reference_frames << "), icp " << t.icp << ", total " << t.total
    << "; elapsed (wall) " << t.wall_total << "\n";
  if (t.search_fabric_ms)
    o << "search fabric time (simulated, twin cycles @ " << t.fabric_clock_mhz.value_or(0) << " MHz): " << *t.search_fabric_ms << " ms\n";
  return o.str();
}

int RunRecognize(const std::vector<std::string>& argv) {
  if (WantsHelp(argv)) {
    std::cout << "usage: covis recognize --model M --scene S [options]\n"
                 "  finds the model (PCD / PLY cloud) in the scene by correspondence grouping and prints each\n"
                 "  instance's pose (model -> scene), correspondences, RMS error and the host CPU time per stage\n"
                 "  --model M --scene S   clouds (.pcd or .ply; organised or not; NaN points skipped)\n"
              << kPipelineHelp
              << "  --out FILE.ply        scene (own colours or grey) + the model placed at each instance (red, green, ...)\n"
                 "  --json FILE.json      instances (R row-major 3x3, t, correspondences, rms) and stage times\n"
                 "  --force               overwrite existing --out / --json files\n"
                 "exit status: 0 with at least one instance, 3 when none was found, 2 on bad input\n";
    return 0;
  }
  std::set<std::string> options = kPipelineOptions;
  options.insert({"--model", "--scene", "--out", "--json"});
  cli::Args args(argv, options, {"--force", "--resolution", "--icp", "--own-shot-searches"});
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'");
  const RecognizerOptions o = ParsePipeline(args);
  const fs::path model_file = args.Require("--model"), scene_file = args.Require("--scene");
  const fs::path out = args.Get("--out", ""), json = args.Get("--json", "");
  cli::FileClaims(args.Flag("--force"))
      .Input("--model", model_file)
      .Input("--scene", scene_file)
      .Output("--out", out)
      .Output("--json", json)
      .Check();
  const Cloud model = LoadCloud(model_file), scene = LoadCloud(scene_file);
  // The accel search with the board / twin settings of the command line (--accel-timeout-ms, --uio-root, ...).
  const std::unique_ptr<CorrespondenceSearch> search = CreateCorrespondenceSearch(o.search, cli::AccelFrom(args));
  const RecognitionResult r = Recognize(model, scene, o, search.get());
  std::cout << Summary(r);
  if (!out.empty()) {
    SaveRecognitionPly(out, model, scene, r);
    std::cout << "wrote " << out.string() << "\n";
  }
  if (!json.empty()) {
    WriteTextFileAtomically(json, RecognitionJson(r, model_file.string(), scene_file.string()));
    std::cout << "wrote " << json.string() << "\n";
  }
  return r.instances.empty() ? 3 : 0;
}

int RunBenchRecognize(const std::vector<std::string>& argv) {
  if (WantsHelp(argv)) {
    std::cout << "usage: covis bench recognize [--model M --scene S] [--runs N] [--out DIR [--force]] [options]\n"
                 "  runs the pipeline N times (default 3) per path and prints the per-stage table (medians):\n"
                 "  software = FLANN search, host CPU time; accelerated = the same pipeline with the search on the\n"
                 "  match accelerator's twin (its search column is simulated fabric time at 150 MHz; every other\n"
                 "  stage is host CPU time of that run); also the exact software search (covis::Matcher bf)\n"
                 "  --model M --scene S   default: <data>/pcl/milk.pcd in <data>/pcl/milk_cartoon_all_small_clorox.pcd\n"
                 "  --paths LIST          comma-separated subset of flann,exact,accel (default: all three; accel is the\n"
                 "                        twin, accel:board the board)\n"
                 "  --accel-runs N        runs of the accelerated path (default 1: the twin simulates slowly on the\n"
                 "                        host and its cycle count does not vary between runs)\n"
              << kPipelineHelp
              << "  --out DIR             write DIR/recognize_stages.{md,csv,json,png} (refuses existing files without --force)\n";
    return 0;
  }
  std::set<std::string> options = kPipelineOptions;
  options.insert({"--model", "--scene", "--runs", "--accel-runs", "--out", "--paths"});
  cli::Args args(argv, options, {"--force", "--resolution", "--icp", "--own-shot-searches"});
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'");
  if (args.Has("--search") || args.Has("--accel") || args.Has("--backend"))
    throw InputError("bench recognize runs every path; use --paths");
  RecognizerOptions o = ParsePipeline(args);
  const fs::path model_file = args.Get("--model", (DataDir() / "pcl/milk.pcd").string());
  const fs::path scene_file = args.Get("--scene", (DataDir() / "pcl/milk_cartoon_all_small_clorox.pcd").string());
  const int runs = args.GetInt("--runs", 3, {1, 100});
  const int accel_runs = args.GetInt("--accel-runs", 1, {1, 100});
  std::vector<std::string> paths;
  if (args.Has("--paths")) {
    std::stringstream ss(args.Get("--paths", ""));
    for (std::string p; std::getline(ss, p, ',');) {
      if (p != "flann" && p != "exact" && p != "accel" && p != "accel:sim" && p != "accel:board")
        throw InputError("--paths: unknown path '" + p + "' (flann, exact, accel, accel:board)");
      paths.push_back(p);
    }
  } else {
    for (const auto& b : CorrespondenceSearchBackends())
      if (b == "flann" || b == "exact" || b == "accel") paths.push_back(b);
  }
  if (paths.empty() || paths[0] != "flann") paths.insert(paths.begin(), "flann");  // the reference column
  const fs::path out = args.Get("--out", "");
  if (!out.empty()) {
    cli::FileClaims claims(args.Flag("--force"));
    claims.Input("--model", model_file).Input("--scene", scene_file).OutputDir("--out", out);
    for (const char* f : {"recognize_stages.md", "recognize_stages.csv", "recognize_stages.json", "recognize_stages.png"})
      claims.Output("--out", out / f);
    claims.Check();
    fs::create_directories(out);
  }
  const Cloud model = LoadCloud(model_file), scene = LoadCloud(scene_file);
  std::vector<StageColumn> columns;
  std::ostringstream extra;
  extra << "  \"model\": \"" << model_file.string() << "\", \"scene\": \"" << scene_file.string() << "\", \"runs\": " << runs << ", \"accel_runs\": " << accel_runs
        << ", \"threads\": " << o.model.threads << ",\n  \"results\": {";
  const accel::AccelOptions accel = cli::AccelFrom(args);  // the board / twin settings of the accel path
  for (std::size_t p = 0; p < paths.size(); ++p) {
    std::unique_ptr<CorrespondenceSearch> search = CreateCorrespondenceSearch(paths[p], accel);
    std::vector<std::vector<double>> stage_runs;
    RecognitionResult last;
    const bool accelerated = paths[p].rfind("accel", 0) == 0;
    const int path_runs = accelerated ? accel_runs : runs;
    for (int i = 0; i < path_runs; ++i) {
      last = Recognize(model, scene, o, search.get());
      // Fabric time exists only after a search that ran on the accelerator (the Matcher reports it per call).
      stage_runs.push_back(StageValues(last, last.times.search_fabric_ms.has_value()));
    }
    char label[96];
    if (last.times.search_fabric_ms)
      std::snprintf(label, sizeof(label), "fabric @%.0f MHz (simulated)", last.times.fabric_clock_mhz.value_or(0));
    else
      std::snprintf(label, sizeof(label), "host CPU time");
    const std::string name = paths[p] == "flann"   ? "software (flann)"
                             : paths[p] == "exact" ? "software (exact bf)"
                             : paths[p] == "accel:board" ? "accelerated (board)"
                                                         : "accelerated (twin)";
    columns.push_back({name, label, MedianStages(stage_runs)});
    std::cerr << name << ": " << last.model_keypoints << " / " << last.scene_keypoints << " keypoints, "
              << last.correspondences << " correspondences, " << last.instances.size() << " instance(s)";
    for (const auto& in : last.instances) std::cerr << " [" << in.correspondences << " corr, rms " << in.rms << "]";
    std::cerr << "\n";
    extra << (p ? ", " : "") << "\"" << paths[p] << "\": {\"keypoints\": [" << last.model_keypoints << ", "
          << last.scene_keypoints << "], \"correspondences\": " << last.correspondences << ", \"instances\": "
          << last.instances.size() << ", \"instance_correspondences\": "
          << (last.instances.empty() ? 0 : last.instances[0].correspondences) << ", \"host_search_ms_median_run\": "
          << columns.back().ms[6] << ", \"search_backend\": \"" << last.search_backend << "\", \"wall_ms_last_run\": "
          << last.times.wall_total;
    if (last.times.search_fabric_ms) extra << ", \"search_fabric_ms\": " << *last.times.search_fabric_ms;
    extra << "}";
  }
  extra << "},\n";
  const std::string table = StageTableMarkdown(columns);
  std::cout << "median of " << runs << " runs (accelerated path: " << accel_runs << "); every stage is host CPU time of this\n"
               "process (all threads summed, so it does not grow with the machine's load) except a search column labelled\n"
               "fabric (the twin's counted cycles at the stated clock)\n\n" << table;
  if (!out.empty()) {
    WriteTextFileAtomically(out / "recognize_stages.md", table);
    WriteTextFileAtomically(out / "recognize_stages.csv", StageTableCsv(columns));
    WriteTextFileAtomically(out / "recognize_stages.json", StageTableJson(columns, extra.str()));
    SaveStageChart(out / "recognize_stages.png", columns, "correspondence grouping: per-stage time [ms], median of " + std::to_string(runs) + " runs");
    std::cout << "\nwrote " << (out / "recognize_stages.{md,csv,json,png}").string() << "\n";
  }
  return 0;
}

}  // namespace

COVIS_CLI_COMMAND("recognize", "3-D object recognition by correspondence grouping (PCL): pose of a model in a scene", RunRecognize);
COVIS_CLI_BENCH("recognize", "per-stage table of correspondence grouping, software vs accelerated search", RunBenchRecognize);

}  // namespace covis
