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

// A trajectory read from a file, with where its stamps came from: a KITTI file without a times file has only
// frame indices, which are no time in seconds and cannot be associated with real stamps.
struct TrajectoryFile {
  std::filesystem::path path;
  Trajectory poses;
  bool frame_indexed = false;  // stamps are the line index 0, 1, 2, ...
};
TrajectoryFile ReadTrajectoryFile(const std::filesystem::path& path, const std::filesystem::path& times = {});

// Throws InputError, naming the files and the way out, when `estimate` and `reference` cannot be associated by
// stamp: one has real stamps and the other only frame indices, or both have frame indices but different pose
// counts (frame i of one is then not known to be frame i of the other).
void CheckAssociable(const TrajectoryFile& estimate, const TrajectoryFile& reference);

void WriteTum(const std::filesystem::path& path, const Trajectory& trajectory);
void WriteKitti(const std::filesystem::path& path, const Trajectory& trajectory);

// Total length of the path through the positions (metres in the trajectory's unit).
double PathLength(const Trajectory& trajectory);

}  // namespace covis::eval
