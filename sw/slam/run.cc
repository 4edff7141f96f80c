#include "sw/slam/run.h"

#include <chrono>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "sw/core/atomic_file.h"
#include "sw/core/cpu_clock.h"
#include "sw/core/error.h"
#include "sw/core/output_folder.h"
#include "sw/core/report_text.h"
#include "sw/sfm/export.h"

namespace covis::slam {
namespace fs = std::filesystem;

void RunOptions::Check() const {
  if (data.empty()) throw InputError("slam: --data is required");
  if (progress_every < 0) throw InputError("slam: progress_every must be >= 0");
  list.Check();
  slam.Check();
}

namespace {

// Every name a run writes in its folder (what --force may replace in a folder without manifest).
const std::set<std::string> kOutputNames = {"trajectory.tum", "pose_graph.g2o", "map.ply",        "map.bt",     "stages.csv",
                                            "stages.json",    "stages.png",     "trajectory.png", "frames.csv", "report.txt"};

bool RanAccelerated(const StageTimer& timer) {
  for (const Stage s : {Stage::kDetection, Stage::kMatching}) {
    if (timer.accel(s).fabric_calls > 0 || timer.accel(s).board_calls > 0) return true;
  }
  return false;
}

struct Pass {
  std::unique_ptr<RgbdSlam> slam;
  double decode_seconds = 0;
};

Pass RunPass(const RgbdList& list, const SlamOptions& options, int progress_every, const char* label) {
  Pass pass;
  pass.slam = std::make_unique<RgbdSlam>(options);
  RgbdSlam& slam = *pass.slam;
  for (size_t i = 0; i < list.entries.size(); ++i) {
    const RgbdEntry& e = list.entries[i];
    const auto t0 = ProcessCpuClock::now();
    const RgbdImages images = LoadRgbdImages(e, options.camera);
    pass.decode_seconds += std::chrono::duration<double>(ProcessCpuClock::now() - t0).count();
    slam.Process(images, e.stamp, e.color.filename().string());
    if (progress_every > 0 && ((i + 1) % static_cast<size_t>(progress_every) == 0 || i + 1 == list.entries.size())) {
      const FrameResult& f = slam.frames().back();
      const StageTimer& t = slam.timer();
      char line[256];
      std::snprintf(line, sizeof(line), "  %sframe %zu/%zu: %s, %d registrations, %d keyframes, %d loop edges, %.1f ms/frame CPU\n",
                    label, i + 1, list.entries.size(), FrameStatusName(f.status), f.registrations, slam.keyframes(),
                    slam.loops().registered, 1e3 * t.TotalSum() / std::max(1, t.frames()));
      std::cerr << line;
    }
  }
  if (progress_every > 0) std::cerr << "  " << label << "optimising the pose graph and building the maps\n";
  slam.Finish();
  return pass;
}

void WriteFramesCsv(const fs::path& path, const RgbdSlam& slam) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "index,stamp,name,status,keyframe,node,detected,lifted,registrations,best_inliers\n";
    for (const FrameResult& f : slam.frames()) {
      out << f.index << "," << std::fixed << std::setprecision(6) << f.stamp << "," << f.name << "," << FrameStatusName(f.status)
          << "," << f.keyframe << "," << f.node << "," << f.detected << "," << f.lifted << "," << f.registrations << ","
          << f.best_inliers << "\n";
    }
  });
}

// Returns the ground truth over the frames that ran (empty without one).
eval::Trajectory Evaluate(const RgbdList& list, RunReport* report) {
  if (list.ground_truth.empty() || report->trajectory.size() < 3) return {};
  const eval::TrajectoryFile gt_file = eval::ReadTrajectoryFile(list.ground_truth);
  if (gt_file.frame_indexed) {
    throw InputError("ground truth " + list.ground_truth.string() +
                     " is KITTI without time stamps (no times.txt beside it); the frames' stamps cannot be matched to it");
  }
  const eval::Trajectory& gt = gt_file.poses;
  eval::Trajectory span;  // the ground truth over the frames that ran
  for (const eval::StampedPose& p : gt) {
    if (p.stamp >= report->trajectory.front().stamp - 0.02 && p.stamp <= report->trajectory.back().stamp + 0.02) span.push_back(p);
  }
  report->ground_truth_length = eval::PathLength(span);
  eval::AteOptions ate;
  ate.align = eval::AlignmentKind::kSe3;
  report->ate = eval::ComputeAte(report->trajectory, gt, ate);
  eval::RpeOptions rpe;
  rpe.delta = 1.0;
  // The TUM benchmark's 1 s RPE needs a run longer than a second.
  if (report->trajectory.back().stamp - report->trajectory.front().stamp > 2 * rpe.delta) {
    report->rpe = eval::ComputeRpe(report->trajectory, gt, rpe);
  }
  return span;
}

// The estimate, SE(3)-aligned onto the ground truth when there is one, seen from above.
void DrawTrajectoryFigure(const fs::path& path, const RunReport& report, const eval::Trajectory& ground_truth) {
  if (ground_truth.empty() || !report.ate) {
    sfm::DrawTrajectories(path, report.trajectory, nullptr);
    return;
  }
  eval::Trajectory aligned = report.trajectory;
  for (auto& p : aligned) p.pose.translation() = report.ate->alignment.Apply(p.pose.translation());
  sfm::DrawTrajectories(path, aligned, &ground_truth, "SE(3)");
}

std::string ExtraJson(const RunReport& r) {
  std::ostringstream extra;
  extra << "\"sequence\": \"" << JsonEscape(r.sequence) << "\", \"front_end\": \"" << JsonEscape(r.front_end) << "\", \"frames\": " << r.frames
        << ", \"tracked\": " << r.tracked << ", \"lost\": " << r.lost << ", \"repeated\": " << r.repeated
        << ", \"keyframes\": " << r.keyframes << ", \"nodes\": " << r.nodes << ", \"edges\": " << r.edges
        << ", \"pruned_edges\": " << r.graph.pruned << ", \"loop_candidates_tested\": " << r.loops.tested
        << ", \"loop_closures_registered\": " << r.loops.registered << ", \"loop_closures_kept\": " << r.loops.kept
        << ", \"registration_silhouette_gradient_ratio\": "
        << r.registration.silhouette_gradient / std::max(1e-9, r.registration.mean_gradient) << ", \"cpu_ms_per_frame\": " << r.tables[0].total_seconds * 1e3 << ", \"decode_ms_per_frame\": " << r.decode_seconds * 1e3;
  if (r.compared) {
    extra << ", \"accelerated_vs_software\": {\"differing_frames\": " << r.differing_frames
          << ", \"max_pose_difference\": " << r.max_pose_difference << "}";
  }
  if (r.ate) {
    extra << ", \"ate_se3_rmse_m\": " << r.ate->translation.rmse << ", \"ate_pairs\": " << r.ate->pairs;
  }
  if (r.rpe) {
    extra << ", \"rpe_1s_trans_rmse_m\": " << r.rpe->translation.rmse << ", \"rpe_1s_rot_rmse_deg\": " << r.rpe->rotation.rmse;
  }
  return extra.str();
}

}  // namespace

RunReport RunSlam(const RunOptions& options) {
  options.Check();
  // `out` is checked before any work and replaced only once the run is complete.
  std::optional<ReportFolder> folder;
  if (!options.out.empty()) folder.emplace(options.out, options.force, kOutputNames, "slam");
  const RgbdList list = ReadRgbdList(options.data, options.list);
  RunReport report;
  report.sequence = list.source + " in " + options.data.string() + " (" + std::to_string(list.entries.size()) + " frames)";
  for (const std::string& g : list.gaps) report.notes.push_back("time gap between " + g);
  if (list.unmatched_color > 0 || list.unmatched_depth > 0) {
    report.notes.push_back(std::to_string(list.unmatched_color) + " colour and " + std::to_string(list.unmatched_depth) +
                           " depth images without a partner within " + std::to_string(options.list.max_time_difference) + " s: skipped");
  }

  Pass main = RunPass(list, options.slam, options.progress_every, "");
  const RgbdSlam& slam = *main.slam;
  const bool accelerated = RanAccelerated(slam.timer());
  Pass software;
  if (accelerated && options.compare_software) {
    SlamOptions sw = options.slam;
    sw.front_end.accel.backend = accel::Backend::kOff;
    software = RunPass(list, sw, options.progress_every, "software path: ");
    report.compared = true;
    const auto& a = slam.frames();
    const auto& b = software.slam->frames();
    for (size_t i = 0; i < a.size(); ++i) {
      const double d = (a[i].pose.translation() - b[i].pose.translation()).norm() + (a[i].pose.rotation() - b[i].pose.rotation()).norm();
      report.max_pose_difference = std::max(report.max_pose_difference, d);
      report.differing_frames += a[i].status != b[i].status || d != 0.0;
    }
  }

  report.front_end = slam.front_end().detector_name + " + " + slam.front_end().matcher_name;
  if (const auto& accelerator = slam.front_end().accelerator; accelerator && options.slam.front_end.accel.backend != accel::Backend::kOff) {
    report.front_end = accel::FrontEndRan(*accelerator);
    report.kernels = accelerator->Uses();
  }
  report.frames = static_cast<int>(slam.frames().size());
  for (const FrameResult& f : slam.frames()) {
    report.tracked += f.status == FrameStatus::kTracked;
    report.repeated += f.status == FrameStatus::kSameDepth || f.status == FrameStatus::kSameColor;
    if (f.status == FrameStatus::kLost) {
      ++report.lost;
      report.lost_frames.push_back(f.index);
    }
  }
  report.keyframes = slam.keyframes();
  report.loops = slam.loops();
  report.registration = slam.registration();
  report.graph = slam.graph_report();
  report.nodes = static_cast<int>(slam.graph().poses.size());
  report.edges = static_cast<int>(slam.graph().edges.size());
  report.map_points = slam.map_points().size();
  report.occupancy_leaves = main.slam->occupancy().leaves();
  report.occupied_leaves = main.slam->occupancy().occupied_leaves();
  report.decode_seconds = (software.slam ? software.decode_seconds : main.decode_seconds) / std::max(1, report.frames);
  const StageTimer& sw_timer = software.slam ? software.slam->timer() : slam.timer();
  if (accelerated) {
    report.tables = {SoftwareTable(sw_timer), AcceleratedTable(slam.timer(), "ran on software")};
    if (!software.slam) report.tables.erase(report.tables.begin());
  } else {
    report.tables = {SoftwareTable(sw_timer), NotAccelerated(SoftwareTable(sw_timer), "not run (--accel off or no accelerator; --accel sim runs the twin)")};
  }
  report.trajectory = slam.Trajectory();
  const eval::Trajectory ground_truth = Evaluate(list, &report);

  if (folder) {
    const fs::path& out = folder->Stage();
    eval::WriteTum(out / "trajectory.tum", report.trajectory);
    WriteG2o((out / "pose_graph.g2o").string(), slam.graph());
    WritePly(out / "map.ply", slam.map_points());
    main.slam->occupancy().WriteBinary(out / "map.bt");
    WriteStagesCsv(out / "stages.csv", report.tables);
    WriteStagesJson(out / "stages.json", report.tables, ExtraJson(report));
    DrawStagesChart(out / "stages.png", report.tables, "covis slam: " + report.sequence);
    DrawTrajectoryFigure(out / "trajectory.png", report, ground_truth);
    WriteFramesCsv(out / "frames.csv", slam);
    WriteTextFileAtomically(out / "report.txt", FormatReport(report));  // last, as in every report folder
    folder->Commit();
  }
  return report;
}

std::string FormatReport(const RunReport& r) {
  std::ostringstream out;
  char buf[512];
  out << "data: " << r.sequence << "\nfront end: " << r.front_end << "\n";
  for (const accel::KernelUse& k : r.kernels) out << "  " << k.Describe() << "\n";
  for (const std::string& n : r.notes) out << "note: " << n << "\n";
  std::snprintf(buf, sizeof(buf),
                "frames %d: tracked %d, lost %d (posed at their predecessor's pose), re-sent captures %d (not registered: a "
                "repeated depth image takes its predecessor's pose, a repeated colour image the pose interpolated between "
                "its neighbours); keyframes %d\n",
                r.frames, r.tracked, r.lost, r.repeated, r.keyframes);
  out << buf;
  if (!r.lost_frames.empty()) {
    out << "tracking lost on frames";
    for (size_t i = 0; i < r.lost_frames.size() && i < 40; ++i) out << " " << r.lost_frames[i];
    if (r.lost_frames.size() > 40) out << " ...";
    out << "\n";
  }
  std::snprintf(buf, sizeof(buf),
                "pose graph: %d nodes, %d edges, %d pruned (variance factor %.2f, %d rounds, %d iterations)\n"
                "loop closures (sampled older keyframes near the pose estimate): %d tested, %d registered, %d kept\n"
                "maps: %zu points in map.ply, %zu OctoMap leaves (%zu occupied)\n",
                r.nodes, r.edges, r.graph.pruned, r.graph.variance_factor, r.graph.rounds, r.graph.iterations, r.loops.tested,
                r.loops.registered, r.loops.kept, r.map_points, r.occupancy_leaves, r.occupied_leaves);
  out << buf;
  if (r.registration.silhouette_pixels > 0) {
    std::snprintf(buf, sizeof(buf),
                  "colour/depth registration: depth silhouettes land on colour gradient %.1f, %.2fx the image mean %.1f "
                  "(%d silhouette pixels of the keyframes)\n",
                  r.registration.silhouette_gradient, r.registration.silhouette_gradient / std::max(1e-9, r.registration.mean_gradient),
                  r.registration.mean_gradient, r.registration.silhouette_pixels);
    out << buf;
  }
  if (r.compared) {
    std::snprintf(buf, sizeof(buf), "accelerated vs software path: %d frames differ (max pose difference %.3g)\n", r.differing_frames,
                  r.max_pose_difference);
    out << buf;
  }
  if (r.ate) {
    std::snprintf(buf, sizeof(buf),
                  "ATE (SE(3)-aligned, no scale) RMSE %.4f m, mean %.4f m, max %.4f m over %d poses (ground-truth path %.2f m)\n",
                  r.ate->translation.rmse, r.ate->translation.mean, r.ate->translation.max, r.ate->pairs, r.ground_truth_length);
    out << buf;
  }
  if (r.rpe) {
    std::snprintf(buf, sizeof(buf), "RPE 1 s: translation RMSE %.4f m, rotation RMSE %.3f deg (%d pairs)\n", r.rpe->translation.rmse,
                  r.rpe->rotation.rmse, r.rpe->pairs);
    out << buf;
  }
  out << "per-stage mean per frame (host-cpu = CPU time of this process on this machine; fabric-sim = twin cycles /\n"
         "clock; graph optimisation and the maps run once at the end and are spread over the frames):\n"
      << FormatStageTables(r.tables);
  if (!r.tables.empty()) {
    std::snprintf(buf, sizeof(buf),
                  "%s path: CPU %.3f ms per frame (elapsed %.3f ms); reading and decoding the images adds %.3f ms CPU per frame\n",
                  r.tables[0].path.c_str(), r.tables[0].total_seconds * 1e3, r.tables[0].wall_seconds * 1e3, r.decode_seconds * 1e3);
    out << buf;
  }
  return out.str();
}

}  // namespace covis::slam
