// The first 100 frames of 7-Scenes redkitchen (real Kinect data, colour not registered to depth) against the
// KinectFusion poses, with the command's documented options.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "sw/core/data_dir.h"
#include "sw/slam/run.h"
#include "tests/unit/slam/slam_test_support.h"

namespace covis::slam {
namespace {
namespace fs = std::filesystem;

TEST(SlamRedkitchen, FirstHundredFramesTrackWithinTwoCentimetres) {
  const auto dir = FindDataFile("7scenes-redkitchen");
  if (!dir) GTEST_SKIP() << "real data not found under " << DataDir();
  RunOptions o;
  o.data = *dir;
  o.out = test::FreshDir("redkitchen");
  o.list.max_frames = 100;
  o.slam.camera.depth_scale = 1000;
  o.slam.camera.depth = ParseIntrinsics("585,585,320,240", "--depth-intrinsics");
  o.slam.camera.color = ParseIntrinsics("525,525,320,240", "--color-intrinsics");
  o.slam.front_end.accel.backend = accel::Backend::kOff;
  const RunReport r = RunSlam(o);
  std::printf("%s", FormatReport(r).c_str());
  EXPECT_EQ(r.frames, 100);
  EXPECT_EQ(r.lost, 0) << FormatReport(r);
  EXPECT_EQ(r.trajectory.size(), 100u);  // every frame has a pose
  ASSERT_TRUE(r.ate.has_value());
  EXPECT_EQ(r.ate->pairs, 100);
  // 0.59 m of ground-truth path; measured 8.7 mm. Poses frozen at the start would be 0.15 m off, a wrong depth scale
  // or a lost rotation several centimetres.
  EXPECT_LT(r.ate->translation.rmse, 0.02) << FormatReport(r);
  EXPECT_GT(r.ground_truth_length, 0.4);
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary((o.out / "map.bt").string()));
  EXPECT_GT(tree.getNumLeafNodes(), 1000u);
}

}  // namespace
}  // namespace covis::slam
