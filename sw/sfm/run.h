#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "sw/accel/accelerator.h"
#include "sw/eval/metrics.h"
#include "sw/sfm/visual_odometry.h"

namespace covis::sfm {

struct RunOptions {
  std::string data;                  // see OpenSequence
  std::filesystem::path calibration; // empty = the calibration found with the data
  std::filesystem::path out;         // empty = write nothing
  bool force = false;                // allow replacing the run in a non-empty `out` (see ReportFolder)
  // `out` is a folder the caller stages and commits (covis demo writes its report folder around the run): the
  // outputs go straight into it.
  bool out_is_staged = false;
  // How the outputs name the data when it is read from elsewhere than where it will be (covis demo reads its
  // sequence from its staging folder); empty = `data`.
  std::filesystem::path data_shown_as;
  bool colmap = false;               // also write OUT/colmap/{cameras,images,points3D}.txt
  int max_frames = 0;
  bool progress = false;             // one line per 20 frames on stderr
  // With an accelerated front end (vo.front_end.backend != off): also run the software path on the same frames,
  // for the software column of the per-stage table and a pose-by-pose comparison of the two paths.
  bool compare_software = true;
  VisualOdometryOptions vo;
  void Check() const;
};

struct RunReport {
  int frames = 0, tracked = 0, lost = 0, keyframes = 0, points = 0;
  int segments = 1;                // map segments (1 + re-initialisations after a loss)
  bool failed = false;
  GateStats gate;                  // gated k-NN selections: queries, accepted, undecidable
  // Accelerated vs software path (when both ran): frames whose status or pose differ, largest pose difference.
  bool compared = false;
  int differing_frames = 0;
  double max_pose_difference = 0;  // max over frames of |t_a - t_s| + |R_a - R_s|_F (map units)
  std::vector<std::string> events;
  std::vector<StageTable> tables;  // software path, accelerated path (software first: speed-ups are against it)
  eval::Trajectory trajectory;
  std::optional<eval::AteResult> ate;   // Sim(3)-aligned, when ground truth is with the data
  std::optional<eval::RpeResult> rpe_frame;  // one-frame RPE (delta = median frame spacing), Sim(3) scale
  double ground_truth_length = 0;
  std::string front_end;            // what ran: "covis::Orb(sim) + covis::Matcher(sim+software)"
  std::vector<accel::KernelUse> kernels;  // per accelerated kernel: where its calls ran, the faults it survived
};

// Runs the pipeline over a sequence, evaluates against ground truth found with the data, and writes the outputs
// (trajectory.tum, trajectory.kitti, map.ply, stages.csv, stages.json, stages.png, trajectory.png, report.txt,
// optional colmap/) into `out` as one ReportFolder (sw/core/output_folder.h): `out` is checked before any work
// and holds the old run until the new one is complete.
RunReport RunSfm(const RunOptions& options);

std::string FormatReport(const RunReport& report);

}  // namespace covis::sfm
