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
  bool force = false;  // allow writing into a non-empty folder
  void Check() const;
};

// Camera-to-world pose of frame i of n: a smooth walk 5 m down the room with a lateral swing, a slow yaw
// (±20°) and small pitch/height changes, so both translation and rotation are exercised.
Eigen::Isometry3d PathPose(int i, int n);

// Writes a TUM-layout RGB-D sequence: rgb/ (BGR PNG), gray/ (PNG), depth/ (16-bit PNG, metres * 5000, 0 = none),
// rgb.txt, depth.txt, gray.txt, groundtruth.txt (camera-to-world, TUM), calibration.yaml (OpenCV camera_matrix,
// zero distortion_coefficients). Deterministic from the seed. Refuses a non-empty folder without `force`.
void WriteSynthSequence(const std::filesystem::path& dir, const SynthOptions& options);

}  // namespace covis::synth
