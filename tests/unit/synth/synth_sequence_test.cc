#include "sw/synth/synth_sequence.h"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "sw/core/error.h"
#include "sw/eval/trajectory.h"
#include "sw/synth/render.h"
#include "sw/synth/scene.h"

namespace covis::synth {
namespace {
namespace fs = std::filesystem;

fs::path FreshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("covis_synth_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

SynthOptions Small() {
  SynthOptions o;
  o.frames = 3;
  o.intrinsics = {160, 120, 131.25, 131.25, 79.5, 59.5};
  return o;
}

cv::Mat Read(const fs::path& p) { return cv::imread(p.string(), cv::IMREAD_UNCHANGED); }

bool Same(const cv::Mat& a, const cv::Mat& b) { return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0; }

TEST(SynthSequence, IsDeterministicFromTheSeed) {
  const fs::path a = FreshDir("a"), b = FreshDir("b"), c = FreshDir("c");
  SynthOptions o = Small();
  WriteSynthSequence(a, o);
  WriteSynthSequence(b, o);
  o.seed = 2;
  WriteSynthSequence(c, o);
  for (const char* f : {"rgb/000001.png", "gray/000001.png", "depth/000001.png"}) {
    ASSERT_FALSE(Read(a / f).empty()) << f;
    EXPECT_TRUE(Same(Read(a / f), Read(b / f))) << f;
  }
  EXPECT_FALSE(Same(Read(a / "gray/000001.png"), Read(c / "gray/000001.png")));
  // Geometry does not depend on the seed, only texture.
  EXPECT_TRUE(Same(Read(a / "depth/000001.png"), Read(c / "depth/000001.png")));
  EXPECT_EQ(Read(a / "depth/000000.png").type(), CV_16UC1);
}

TEST(SynthSequence, WritesTumLayoutWithTheTruePath) {
  const fs::path d = FreshDir("tum");
  WriteSynthSequence(d, Small());
  for (const char* f : {"rgb.txt", "depth.txt", "gray.txt", "groundtruth.txt", "calibration.yaml"}) EXPECT_TRUE(fs::exists(d / f)) << f;
  const eval::Trajectory gt = eval::ReadTum(d / "groundtruth.txt");
  ASSERT_EQ(gt.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(gt[i].pose.isApprox(PathPose(i, 3), 1e-6));
    EXPECT_NEAR(gt[i].stamp, i / 30.0, 1e-6);
  }
}

TEST(SynthSequence, DepthIsConsistentWithGeometry) {
  // Looking straight down +z from the origin of an empty-ish view, the centre pixel hits the back wall z = 6 or a
  // box front face; check the rendered depth against an independent ray cast of the same pixel.
  const Scene scene = MakeRoomScene(1);
  const Intrinsics in{64, 48, 50, 50, 31.5, 23.5};
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(3.0, -1.0, -5.0);  // near the left... right wall corner, no box in the way
  const View v = Render(scene, in, pose);
  // The ray through the principal point travels along +z from z=-5 to the back wall at z=6: depth 11 m.
  EXPECT_NEAR(v.depth.at<float>(23, 31), 11.0f, 0.05f);
  // A ray to the right wall x=4 from x=3: pixel column with (u - cx)/fx = 1/d for depth d.
  // Depth at any pixel p satisfies the wall equation: check the floor (y = 1.5) at the bottom row.
  const double ny = (47 - in.cy) / in.fy;  // y = -1 + z * ny hits 1.5 at z = 2.5 / ny
  const float d = v.depth.at<float>(47, 31);
  EXPECT_NEAR(d, 2.5 / ny, 0.05);
  EXPECT_GT(cv::norm(v.gray, cv::NORM_INF), 0);
}

TEST(SynthSequence, RefusesNonEmptyFolderAndBadOptions) {
  const fs::path d = FreshDir("busy");
  fs::create_directories(d);
  std::ofstream(d / "keep.txt") << "x";
  EXPECT_THROW(WriteSynthSequence(d, Small()), InputError);
  SynthOptions bad = Small();
  bad.frames = 1;
  EXPECT_THROW(WriteSynthSequence(FreshDir("bad"), bad), InputError);
}

}  // namespace
}  // namespace covis::synth
