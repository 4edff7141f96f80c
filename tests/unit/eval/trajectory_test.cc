#include "sw/eval/trajectory.h"

#include <unistd.h>

#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis::eval {
namespace {

std::filesystem::path WriteTemp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("covis_eval_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(Trajectory, ReadsTumAndNormalisesQuaternions) {
  const auto path = WriteTemp("a.txt", "# c\n2.0 1 2 3 0 0 0 2\n1.0,0,0,0,0,0,0.7071,0.7071\n");
  const Trajectory t = ReadTum(path);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_DOUBLE_EQ(t[0].stamp, 1.0);
  EXPECT_NEAR(t[0].pose.linear()(1, 0), 1.0, 1e-9);
  EXPECT_NEAR(t[1].pose.translation().z(), 3.0, 1e-12);
  EXPECT_NEAR(t[1].pose.linear().determinant(), 1.0, 1e-12);
}

TEST(Trajectory, RoundTripsTumAndKitti) {
  Trajectory t(3);
  for (int i = 0; i < 3; ++i) {
    t[i].stamp = 0.1 * i;
    t[i].pose = Eigen::Translation3d(i, -i, 2 * i) * Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d(1, 2, 3).normalized());
  }
  const auto tum = std::filesystem::temp_directory_path() / "covis_eval_rt.tum";
  const auto kitti = std::filesystem::temp_directory_path() / "covis_eval_rt.kitti";
  WriteTum(tum, t);
  WriteKitti(kitti, t);
  const Trajectory a = ReadTum(tum), b = ReadKitti(kitti);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(a[i].pose.isApprox(t[i].pose, 1e-6));
    EXPECT_TRUE(b[i].pose.isApprox(t[i].pose, 1e-6));
    EXPECT_DOUBLE_EQ(b[i].stamp, i);  // no times file: stamps are frame indices
  }
  EXPECT_NEAR(PathLength(t), 2 * std::sqrt(6.0), 1e-12);
}

TEST(Trajectory, RefusesCorruptFilesWithFileAndLine) {
  const auto bad_count = WriteTemp("b.txt", "1 2 3\n");
  const auto bad_number = WriteTemp("c.txt", "1 0 0 0 0 0 0 1\n2 0 0 x 0 0 0 1\n");
  const auto zero_q = WriteTemp("d.txt", "1 0 0 0 0 0 0 0\n");
  const auto dup = WriteTemp("e.txt", "1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n");
  const auto empty = WriteTemp("f.txt", "# nothing\n");
  const auto not_rot = WriteTemp("g.txt", "2 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_THROW(ReadTrajectory(bad_count), InputError);
  try {
    ReadTum(bad_number);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("c.txt:2"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadTum(zero_q), InputError);
  EXPECT_THROW(ReadTum(dup), InputError);
  EXPECT_THROW(ReadTum(empty), InputError);
  EXPECT_THROW(ReadKitti(not_rot), InputError);
  EXPECT_THROW(ReadTum("/nonexistent/covis.txt"), InputError);
  const auto times = WriteTemp("h.txt", "0\n");
  const auto two = WriteTemp("i.txt", "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_THROW(ReadKitti(two, times), InputError);  // count mismatch
}

// KITTI poses 0..9 m along x; with `times` their stamps are 0.0, 0.1, ... s.
std::filesystem::path WriteKittiDir(const std::string& name, bool times) {
  const auto dir = std::filesystem::temp_directory_path() / ("covis_eval_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::create_directories(dir);
  std::ofstream poses(dir / "poses.txt"), stamps;
  if (times) stamps.open(dir / "times.txt");
  for (int i = 0; i < 10; ++i) {
    poses << "1 0 0 " << i << " 0 1 0 0 0 0 1 0\n";
    if (times) stamps << 0.1 * i << "\n";
  }
  return dir;
}

TEST(Trajectory, KittiWithoutTimesIsFrameIndexed) {
  const auto stamped = WriteKittiDir("stamped", true), unstamped = WriteKittiDir("unstamped", false);
  EXPECT_FALSE(ReadTrajectoryFile(stamped / "poses.txt").frame_indexed);
  EXPECT_TRUE(ReadTrajectoryFile(unstamped / "poses.txt").frame_indexed);
  EXPECT_FALSE(ReadTrajectoryFile(unstamped / "poses.txt", stamped / "times.txt").frame_indexed);
  std::filesystem::remove_all(stamped);
  std::filesystem::remove_all(unstamped);
}

TEST(Trajectory, FrameIndicesAndRealStampsDoNotAssociate) {
  const auto stamped = WriteKittiDir("stamped2", true), unstamped = WriteKittiDir("unstamped2", false);
  const TrajectoryFile s = ReadTrajectoryFile(stamped / "poses.txt"), u = ReadTrajectoryFile(unstamped / "poses.txt");
  EXPECT_THROW(CheckAssociable(u, s), InputError);
  EXPECT_THROW(CheckAssociable(s, u), InputError);
  EXPECT_NO_THROW(CheckAssociable(u, u));
  EXPECT_NO_THROW(CheckAssociable(s, s));
  TrajectoryFile shorter = u;
  shorter.poses.pop_back();
  EXPECT_THROW(CheckAssociable(shorter, u), InputError);
  std::filesystem::remove_all(stamped);
  std::filesystem::remove_all(unstamped);
}

}  // namespace
}  // namespace covis::eval
