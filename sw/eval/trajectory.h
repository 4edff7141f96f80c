#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/SVD>

namespace covis::eval {

// One pose of a trajectory: camera-to-world (T_world_cam), as TUM and KITTI files store it.
struct StampedPose {
  double stamp = 0.0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

using Trajectory = std::vector<StampedPose>;  // sorted by stamp, stamps unique

// TUM format: "stamp tx ty tz qx qy qz qw" per line ('#' comments, blank lines and ',' separators allowed).
// Quaternions are normalised (TUM files print few decimals). Throws InputError naming file and line for a
// malformed line, a zero quaternion, non-finite values, duplicate stamps, or an empty trajectory.
Trajectory ReadTum(const std::filesystem::path& path);

// KITTI odometry format: 12 row-major numbers of the 3x4 T_world_cam per line. Stamps come from `times`
// (one per line, same count) or, when `times` is empty, are the line index (frame i at i seconds).
Trajectory ReadKitti(const std::filesystem::path& path, const std::filesystem::path& times = {});

// Reads either format: a file whose first data line has 12 numbers is KITTI (times.txt beside it is used if
// present and `times` is empty), 8 numbers is TUM.
Trajectory ReadTrajectory(const std::filesystem::path& path, const std::filesystem::path& times = {});

void WriteTum(const std::filesystem::path& path, const Trajectory& trajectory);
void WriteKitti(const std::filesystem::path& path, const Trajectory& trajectory);

// Total length of the path through the positions (metres in the trajectory's unit).
double PathLength(const Trajectory& trajectory);

}  // namespace covis::eval
