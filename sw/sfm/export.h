#pragma once

#include <filesystem>
#include <string>

#include "sw/eval/trajectory.h"
#include "sw/sfm/camera.h"
#include "sw/sfm/visual_odometry.h"

namespace covis::sfm {

// Tracked frames as a camera-to-world trajectory with the frames' own stamps (lost / initialising frames have
// no pose and are left out; the run report lists them).
eval::Trajectory TrackedTrajectory(const VisualOdometry& vo);

// Map points seen by >= 2 keyframes, plus the keyframe centres in red, as ASCII PLY.
void WritePly(const std::filesystem::path& path, const Map& map);

// COLMAP text model (cameras.txt, images.txt, points3D.txt) of the keyframes, PINHOLE camera.
void WriteColmap(const std::filesystem::path& dir, const Map& map, const Camera& camera, const std::vector<FrameResult>& frames);

// Top view (x-z plane) of estimate and, if given, the Sim(3)-aligned reference, as PNG.
// `alignment` names how the estimate was aligned onto the reference ("Sim(3)", "SE(3)") for the caption.
void DrawTrajectories(const std::filesystem::path& path, const eval::Trajectory& estimate, const eval::Trajectory* reference_aligned,
                      const std::string& alignment = "Sim(3)");

}  // namespace covis::sfm
