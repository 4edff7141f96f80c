#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "sw/eval/metrics.h"
#include "sw/sfm/visual_odometry.h"

namespace covis::sfm {

struct RunOptions {
  std::string data;                  // see OpenSequence
  std::filesystem::path calibration; // empty = the calibration found with the data
  std::filesystem::path out;         // empty = write nothing
  bool force = false;                // allow writing into a non-empty `out`
  bool colmap = false;               // also write OUT/colmap/{cameras,images,points3D}.txt
  int max_frames = 0;
  bool progress = false;             // one line per 20 frames on stderr
  VisualOdometryOptions vo;
  void Check() const;
};

struct RunReport {
  int frames = 0, tracked = 0, lost = 0, keyframes = 0, points = 0;
  bool failed = false;
  std::vector<std::string> events;
  std::vector<StageTable> tables;  // software path, accelerated path
  eval::Trajectory trajectory;
  std::optional<eval::AteResult> ate;   // Sim(3)-aligned, when ground truth is with the data
  std::optional<eval::RpeResult> rpe_frame;  // one-frame RPE (delta = median frame spacing), Sim(3) scale
  double ground_truth_length = 0;
  std::string front_end;
};

// Runs the pipeline over a sequence, evaluates against ground truth found with the data, and writes the outputs
// (trajectory.tum, trajectory.kitti, map.ply, stages.csv, stages.json, stages.png, trajectory.png, report.txt,
// optional colmap/). Refuses a non-empty `out` without `force` (InputError) before doing any work.
RunReport RunSfm(const RunOptions& options);

std::string FormatReport(const RunReport& report);

}  // namespace covis::sfm
