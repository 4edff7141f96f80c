#include "sw/sfm/run.h"

#include <algorithm>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/output_folder.h"
#include "sw/core/report_text.h"
#include "sw/sfm/export.h"
#include "sw/sfm/sequence.h"

namespace covis::sfm {
namespace fs = std::filesystem;

void RunOptions::Check() const {
  if (data.empty()) throw InputError("sfm: --data is required");
  if (max_frames < 0) throw InputError("sfm: --frames must be >= 0");
  vo.Check();
}

namespace {

// Every name a run writes at the top of its folder (what --force may replace in a folder without manifest).
const std::set<std::string> kOutputNames = {"trajectory.tum", "trajectory.kitti", "map.ply",       "stages.csv",
                                            "stages.json",    "stages.png",       "trajectory.png", "frames.csv",
                                            "colmap",         "report.txt"};

Camera CameraFor(const RunOptions& options, const Sequence& sequence) {
  if (!options.calibration.empty()) return ReadCalibration(options.calibration);
  if (auto c = sequence.Calibration()) return *c;
  throw InputError("no calibration for " + options.data + ": pass --calib FILE (KITTI calib.txt or OpenCV YAML)");
}

// The visual odometry of the run, on the front end options.vo names, and, when that front end is accelerated and
// options.compare_software is set, a software-only one that runs on the same frames.
struct Pipelines {
  std::unique_ptr<VisualOdometry> vo;
  std::unique_ptr<VisualOdometry> software;  // null when only one path runs
  bool accelerated = false;
};

// Where the ORB and matcher backends are created (by the VisualOdometry constructors, see CreateFrontEnd) and the
// accelerator options are read.
Pipelines CreatePipelines(const RunOptions& options, const Camera& camera) {
  Pipelines p;
  p.vo = std::make_unique<VisualOdometry>(camera, options.vo);
  // "auto" without a board resolves to software: then there is one path only.
  p.accelerated = options.vo.front_end.backend != FrontEndBackend::kOff &&
                  (p.vo->front_end().detector_run || p.vo->front_end().matcher_run ||
                   options.vo.front_end.backend != FrontEndBackend::kAuto);
  if (p.accelerated && options.compare_software) {
    VisualOdometryOptions sw = options.vo;
    sw.front_end.backend = FrontEndBackend::kOff;
    sw.front_end_factory = nullptr;
    p.software = std::make_unique<VisualOdometry>(camera, sw);
  }
  return p;
}

// Feeds every frame of the sequence to each pipeline; returns the number of frames.
int ProcessSequence(Sequence* sequence, const Pipelines& pipelines, bool progress) {
  VisualOdometry& vo = *pipelines.vo;
  int frames = 0;
  while (auto frame = sequence->Next()) {
    vo.Process(*frame);
    if (pipelines.software) pipelines.software->Process(*frame);
    ++frames;
    if (progress && frames % 20 == 0) {
      std::cerr << "  frame " << frames << ": " << ToString(vo.frames().back().status) << ", "
                << vo.map().keyframes.size() << " keyframes\n";
    }
  }
  return frames;
}

// Frame-by-frame comparison of the accelerated path `a` with the software path `b`.
void CompareWithSoftware(const VisualOdometry& accelerated, const VisualOdometry& software, RunReport* report) {
  report->compared = true;
  const auto& a = accelerated.frames();
  const auto& b = software.frames();
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i >= a.size() || i >= b.size() || a[i].status != b[i].status) {
      ++report->differing_frames;
      continue;
    }
    const double d = (a[i].pose.t - b[i].pose.t).norm() + (a[i].pose.R - b[i].pose.R).norm();
    report->max_pose_difference = std::max(report->max_pose_difference, d);
    report->differing_frames += d != 0.0;
  }
}

void Summarise(const VisualOdometry& vo, RunReport* report) {
  report->segments = vo.segments();
  report->gate = vo.gate_stats();
  for (const FrameResult& f : vo.frames()) {
    report->tracked += f.status == FrameStatus::kTracked;
    report->lost += f.status != FrameStatus::kTracked;
  }
  report->failed = vo.failed();
  report->events = vo.events();
  report->keyframes = static_cast<int>(vo.map().keyframes.size());
  for (const MapPoint& p : vo.map().points) report->points += !p.bad && p.observations.size() >= 2;
  report->trajectory = TrackedTrajectory(vo);
  report->front_end = vo.front_end().detector_name + " + " + vo.front_end().matcher_name;
  if (const auto& accelerator = vo.front_end().accelerator) {
    // The names say what was asked for; after a fallback the calls tell what ran.
    report->front_end = accel::FrontEndRan(*accelerator);
    report->kernels = accelerator->Uses();
  }
}

// The software path's table first (speed-ups are against it), then the accelerated path's.
std::vector<StageTable> StageTables(const Pipelines& pipelines) {
  const VisualOdometry& sw_run = pipelines.software ? *pipelines.software : *pipelines.vo;
  const StageTable software = sw_run.timer().HostTable("software");
  if (!pipelines.accelerated) {
    return {software, AcceleratedPlaceholder(software, "not run (--accel off; --accel sim runs the twin)")};
  }
  const FrontEnd& front_end = pipelines.vo->front_end();
  const StageTable acc = AcceleratedTable(pipelines.vo->timer(), front_end.detector_note, front_end.matcher_note);
  return pipelines.software ? std::vector<StageTable>{software, acc} : std::vector<StageTable>{acc};
}

double MedianSpacing(const eval::Trajectory& trajectory) {
  std::vector<double> spacing;
  for (size_t i = 1; i < trajectory.size(); ++i) spacing.push_back(trajectory[i].stamp - trajectory[i - 1].stamp);
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  return spacing[spacing.size() / 2];
}

// Sim(3)-aligned ATE and one-frame RPE against the ground truth found with the data; returns that ground truth,
// or nothing when there is none or fewer than 3 frames were tracked.
std::optional<eval::Trajectory> EvaluateAgainstGroundTruth(const Sequence& sequence, RunReport* report) {
  if (sequence.GroundTruth().empty() || report->trajectory.size() < 3) return std::nullopt;
  eval::Trajectory gt = eval::ReadTrajectory(sequence.GroundTruth(), sequence.Times());
  report->ground_truth_length = eval::PathLength(gt);
  eval::AteOptions ate;
  ate.align = eval::AlignmentKind::kSim3;
  ate.max_time_difference = 0.02;
  report->ate = eval::ComputeAte(report->trajectory, gt, ate);
  eval::RpeOptions rpe;
  rpe.delta = MedianSpacing(gt);
  rpe.scale = report->ate->alignment.scale;
  report->rpe_frame = eval::ComputeRpe(report->trajectory, gt, rpe);
  return gt;
}

// The run's figures for stages.json, besides the stage table.
std::string StagesJsonFields(const std::string& sequence, const RunReport& report) {
  std::ostringstream extra;
  extra << "\"sequence\": \"" << JsonEscape(sequence) << "\", \"front_end\": \"" << JsonEscape(report.front_end)
        << "\", \"frames\": " << report.frames << ", \"tracked\": " << report.tracked << ", \"lost\": " << report.lost
        << ", \"failed\": " << (report.failed ? "true" : "false") << ", \"keyframes\": " << report.keyframes
        << ", \"segments\": " << report.segments << ", \"cpu_ms_per_frame\": " << report.tables[0].total_seconds * 1e3
        << ", \"wall_ms_per_frame\": " << report.tables[0].wall_seconds * 1e3;
  if (report.compared) {
    extra << ", \"accelerated_vs_software\": {\"differing_frames\": " << report.differing_frames
          << ", \"max_pose_difference\": " << report.max_pose_difference << "}";
  }
  if (report.ate) {
    extra << ", \"ate_sim3_rmse_m\": " << report.ate->translation.rmse << ", \"ate_pairs\": " << report.ate->pairs
          << ", \"rpe_frame_trans_rmse_m\": " << report.rpe_frame->translation.rmse
          << ", \"rpe_frame_rot_rmse_deg\": " << report.rpe_frame->rotation.rmse;
  }
  return extra.str();
}

// The estimate, Sim(3)-aligned onto `reference` when there is one.
void DrawTrajectoryFigure(const fs::path& path, const RunReport& report, const eval::Trajectory* reference) {
  if (!reference) {
    DrawTrajectories(path, report.trajectory, nullptr);
    return;
  }
  eval::Trajectory aligned = report.trajectory;
  for (auto& p : aligned) {
    const Eigen::Vector3d c = report.ate->alignment.Apply(p.pose.translation());
    p.pose.translation() = c;
  }
  DrawTrajectories(path, aligned, reference);
}

void WriteFramesCsv(const fs::path& path, const std::vector<FrameResult>& results) {
  WriteFileAtomically(path, [&](std::ostream& frames) {
    frames << "index,stamp,name,status,keyframe,matches,inliers,segment\n";
    for (const FrameResult& f : results) {
      frames << f.index << "," << std::fixed << std::setprecision(6) << f.stamp << "," << f.name << "," << ToString(f.status)
             << "," << f.keyframe << "," << f.matches << "," << f.inliers << "," << f.segment << "\n";
    }
  });
}

// The sequence as the outputs name it.
std::string DataDescription(const RunOptions& options, const Sequence& sequence) {
  std::string text = sequence.Describe();
  const std::size_t at = options.data_shown_as.empty() ? std::string::npos : text.find(options.data);
  if (at != std::string::npos) text.replace(at, options.data.size(), options.data_shown_as.string());
  return text;
}

// report.txt last, so that a folder with report.txt is complete also where no manifest is looked at.
void WriteOutputs(const fs::path& out, const RunOptions& options, const Sequence& sequence, const VisualOdometry& vo,
                  const Camera& camera, const RunReport& report, const eval::Trajectory* reference) {
  eval::WriteTum(out / "trajectory.tum", report.trajectory);
  eval::WriteKitti(out / "trajectory.kitti", report.trajectory);
  WritePly(out / "map.ply", vo.map());
  WriteStagesCsv(out / "stages.csv", report.tables);
  WriteStagesJson(out / "stages.json", report.tables, StagesJsonFields(DataDescription(options, sequence), report));
  DrawStagesChart(out / "stages.png", report.tables, "covis sfm: " + DataDescription(options, sequence));
  DrawTrajectoryFigure(out / "trajectory.png", report, reference);
  WriteFramesCsv(out / "frames.csv", vo.frames());
  if (options.colmap) WriteColmap(out / "colmap", vo.map(), camera, vo.frames());
  WriteTextFileAtomically(out / "report.txt", FormatReport(report));
}

}  // namespace

RunReport RunSfm(const RunOptions& options) {
  options.Check();
  // `out` is checked before any work and replaced only once the run is complete.
  std::optional<ReportFolder> folder;
  if (!options.out.empty() && !options.out_is_staged) folder.emplace(options.out, options.force, kOutputNames, "sfm");
  std::unique_ptr<Sequence> sequence = OpenSequence(options.data, options.max_frames);
  const Camera camera = CameraFor(options, *sequence);
  const Pipelines pipelines = CreatePipelines(options, camera);
  RunReport report;
  report.frames = ProcessSequence(sequence.get(), pipelines, options.progress);
  if (report.frames == 0) throw InputError("no frames in " + options.data);
  pipelines.vo->Finish();
  if (pipelines.software) {
    pipelines.software->Finish();
    CompareWithSoftware(*pipelines.vo, *pipelines.software, &report);
  }
  Summarise(*pipelines.vo, &report);
  report.tables = StageTables(pipelines);
  const std::optional<eval::Trajectory> ground_truth = EvaluateAgainstGroundTruth(*sequence, &report);
  if (!options.out.empty()) {
    WriteOutputs(folder ? folder->Stage() : options.out, options, *sequence, *pipelines.vo, camera, report,
                 ground_truth ? &*ground_truth : nullptr);
  }
  if (folder) folder->Commit();
  return report;
}

std::string FormatReport(const RunReport& r) {
  std::ostringstream out;
  out << "front end: " << r.front_end << "\n";
  for (const accel::KernelUse& k : r.kernels) out << "  " << k.Describe() << "\n";
  out
      << "frames " << r.frames << ", tracked " << r.tracked << ", without pose " << r.lost << (r.failed ? " (RUN STOPPED)" : "")
      << ", keyframes " << r.keyframes << ", map points " << r.points << ", map segments " << r.segments << "\n";
  if (r.gate.queries > 0) {
    out << "gated k-NN selection: " << r.gate.queries << " queries, " << r.gate.accepted << " matches, " << r.gate.undecidable
        << " dropped as undecidable from k neighbours\n";
  }
  if (r.compared) {
    out << "accelerated vs software path: " << r.differing_frames << " frames differ (max pose difference "
        << r.max_pose_difference << ")\n";
  }
  for (const std::string& e : r.events) {
    if (e.find("lost") != std::string::npos || e.find("stopped") != std::string::npos || e.find("initialised") != std::string::npos ||
        e.find("failed") != std::string::npos || e.find("relocalised") != std::string::npos) {
      out << "  " << e << "\n";
    }
  }
  if (r.ate) {
    char buf[256];
    std::snprintf(buf, sizeof(buf),
                  "ATE (Sim(3)-aligned) RMSE %.4f m over %d poses (ground-truth path %.1f m, scale %.4f)\n"
                  "RPE one frame: trans RMSE %.4f m, rot RMSE %.4f deg (%d pairs)\n",
                  r.ate->translation.rmse, r.ate->pairs, r.ground_truth_length, r.ate->alignment.scale,
                  r.rpe_frame->translation.rmse, r.rpe_frame->rotation.rmse, r.rpe_frame->pairs);
    out << buf;
  }
  out << "per-stage mean per frame (host-cpu = CPU time of this process, all threads, on this machine; fabric-sim =\n"
         "twin cycles / clock; speed-up = software / accelerated):\n"
      << FormatStageTables(r.tables);
  if (!r.tables.empty()) {
    char buf[128];
    std::snprintf(buf, sizeof(buf), "%s path: CPU %.3f ms per frame, elapsed (wall) %.3f ms per frame (wall includes waiting for a loaded machine)\n",
                  r.tables[0].path.c_str(), r.tables[0].total_seconds * 1e3, r.tables[0].wall_seconds * 1e3);
    out << buf;
  }
  return out.str();
}

}  // namespace covis::sfm
