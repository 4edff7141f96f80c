#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Geometry>

#include "sw/synth/render.h"

namespace covis::synth {

struct SynthOptions {
  int frames = 120;
  uint64_t seed = 1;
  double fps = 30;
  Intrinsics intrinsics;
  bool force = false;  // allow replacing an earlier sequence in the folder (see ReportFolder)
  void Check() const;
};

// Camera-to-world pose of frame i of n: a smooth walk 5 m down the room with a lateral swing, a slow yaw
// (±20°) and small pitch/height changes, so both translation and rotation are exercised.
Eigen::Isometry3d PathPose(int i, int n);

// Writes a TUM-layout RGB-D sequence: rgb/ (BGR PNG), gray/ (PNG), depth/ (16-bit PNG, metres * 5000, 0 = none),
// rgb.txt, depth.txt, gray.txt, groundtruth.txt (camera-to-world, TUM), calibration.yaml (OpenCV camera_matrix,
// zero distortion_coefficients). Deterministic from the seed. `dir` is written as one ReportFolder
// (sw/core/output_folder.h): a non-empty folder is refused without `force`, and holds the old sequence until the new
// one is complete.
void WriteSynthSequence(const std::filesystem::path& dir, const SynthOptions& options);

// The same files written straight into `dir` (created if needed), for a caller that stages the folder itself.
void WriteSynthFiles(const std::filesystem::path& dir, const SynthOptions& options);

}  // namespace covis::synth
