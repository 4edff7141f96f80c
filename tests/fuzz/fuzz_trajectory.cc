// The trajectory readers: eval::ReadTum, eval::ReadKitti (with and without a times file), eval::ReadTrajectoryFile
// (the format guess) and the KITTI pose reader of the ORB quality protocol (LoadKittiPoses). The input is the
// trajectory, then after a NUL byte the times file. What a reader returns must keep its promises: stamps sorted and
// unique, finite poses, proper rotations.
#include <cmath>

#include "sw/core/error.h"
#include "sw/eval/trajectory.h"
#include "sw/orb/orb_quality.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;

namespace {

void CheckTrajectory(const covis::eval::Trajectory& trajectory) {
  Expect(!trajectory.empty(), "a trajectory read has poses");
  for (size_t i = 0; i < trajectory.size(); ++i) {
    const auto& p = trajectory[i];
    Expect(std::isfinite(p.stamp), "finite stamps");
    if (i > 0) Expect(trajectory[i - 1].stamp < p.stamp, "stamps sorted and unique");
    Expect(p.pose.matrix().allFinite(), "finite poses");
    const Eigen::Matrix3d r = p.pose.linear();
    Expect((r * r.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 && r.determinant() > 0, "a rotation");
  }
}

template <typename Read>
void Try(Read read) {
  try {
    read();
  } catch (const covis::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto [poses, stamps] = covis::fuzz::SplitAtNul(covis::fuzz::AsText(data, size));
  // No times.txt beside it: ReadTrajectoryFile would take that one for a KITTI file.
  const auto trajectory = covis::fuzz::WriteScratch("trajectory", poses);
  const auto times = covis::fuzz::WriteScratch("stamps", stamps);
  Try([&] { CheckTrajectory(covis::eval::ReadTum(trajectory)); });
  Try([&] { CheckTrajectory(covis::eval::ReadKitti(trajectory)); });
  Try([&] { CheckTrajectory(covis::eval::ReadKitti(trajectory, times)); });
  Try([&] {
    const covis::eval::TrajectoryFile file = covis::eval::ReadTrajectoryFile(trajectory, times);
    CheckTrajectory(file.poses);
    Expect(!file.frame_indexed, "a times file given: stamps in seconds");
  });
  Try([&] {
    const covis::eval::TrajectoryFile file = covis::eval::ReadTrajectoryFile(trajectory);
    CheckTrajectory(file.poses);
  });
  Try([&] { covis::LoadKittiPoses(trajectory); });
  return 0;
}
