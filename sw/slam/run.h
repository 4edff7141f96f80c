#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sw/accel/accelerator.h"
#include "sw/eval/metrics.h"
#include "sw/slam/rgbd_list.h"
#include "sw/slam/rgbd_slam.h"

namespace covis::slam {

struct RunOptions {
  std::filesystem::path data;  // TUM-style RGB-D folder (ReadRgbdList)
  std::filesystem::path out;   // empty = write nothing
  bool force = false;          // allow writing into a non-empty `out`
  int progress_every = 0;      // a progress line on stderr every N frames (0 = none)
  // With an accelerated front end: also run the software path on the same frames, for the software column of the
  // per-stage table and a frame-by-frame comparison of the poses.
  bool compare_software = true;
  RgbdListOptions list;
  SlamOptions slam;
  void Check() const;
};

struct RunReport {
  std::string sequence;   // what was read
  std::string front_end;  // detector + matcher and where they ran
  std::vector<accel::KernelUse> kernels;  // per accelerated kernel: where its calls ran, the faults it survived
  int frames = 0, tracked = 0, lost = 0, repeated = 0, keyframes = 0;
  std::vector<int> lost_frames;
  LoopStats loops;
  RegistrationCheck registration;
  PoseGraphReport graph;
  int nodes = 0, edges = 0;
  size_t map_points = 0, occupancy_leaves = 0, occupied_leaves = 0;
  std::vector<StageTable> tables;  // software first (speed-ups are against it), then accelerated
  double decode_seconds = 0;       // mean per frame, host CPU: reading and decoding the images (not in the table)
  std::vector<std::string> notes;  // list gaps, unmatched images
  bool compared = false;           // accelerated and software paths both ran
  int differing_frames = 0;
  double max_pose_difference = 0;  // max over frames of |t_a - t_s| + |R_a - R_s|_F
  eval::Trajectory trajectory;
  std::optional<eval::AteResult> ate;  // SE(3)-aligned, against groundtruth.txt when the folder has one
  std::optional<eval::RpeResult> rpe;  // 1 s
  double ground_truth_length = 0;
};

// Reads the folder, runs the pipeline, evaluates against the ground truth found with it and writes OUT/
// trajectory.tum, pose_graph.g2o, map.ply, map.bt, stages.csv, stages.json, stages.png, trajectory.png, frames.csv
// and report.txt. Refuses a non-empty `out` without `force` (InputError) before reading any image.
RunReport RunSlam(const RunOptions& options);

std::string FormatReport(const RunReport& report);

}  // namespace covis::slam
