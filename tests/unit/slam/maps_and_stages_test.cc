#include <fstream>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "sw/core/error.h"
#include "sw/slam/occupancy_map.h"
#include "sw/slam/point_map.h"
#include "sw/slam/rgbd_images.h"
#include "sw/slam/slam_stages.h"
#include "tests/unit/slam/slam_test_support.h"

namespace covis::slam {
namespace {
namespace fs = std::filesystem;

TEST(PointMap, VoxelCloudKeepsOneMeanPointPerVoxel) {
  VoxelCloud cloud(0.1);
  cloud.Add(Eigen::Vector3f(0.01f, 0.01f, 0.01f), cv::Vec3b(0, 0, 0));
  cloud.Add(Eigen::Vector3f(0.03f, 0.05f, 0.07f), cv::Vec3b(100, 50, 20));
  cloud.Add(Eigen::Vector3f(-0.01f, 0.0f, 0.0f), cv::Vec3b(9, 9, 9));  // the neighbouring voxel
  ASSERT_EQ(cloud.size(), 2u);
  for (const ColoredPoint& p : cloud.Points()) {
    if (p.position.x() > 0) {
      EXPECT_NEAR(p.position.y(), 0.03f, 1e-6);
      EXPECT_EQ(p.bgr, cv::Vec3b(50, 25, 10));
    }
  }
  EXPECT_THROW(VoxelCloud(0.0), InputError);
}

TEST(PointMap, FrameCloudHasOnlyValidDepthAndThePlyFileSaysHowMany) {
  const RgbdCamera camera;
  cv::Mat raw(480, 640, CV_16UC1, cv::Scalar(10000));  // 2 m
  raw(cv::Rect(0, 0, 320, 480)).setTo(0);                // left half: no depth
  const cv::Mat color(480, 640, CV_8UC3, cv::Scalar(10, 20, 30));
  const std::vector<ColoredPoint> points = FrameCloud(DepthToMetres(raw, camera), color, camera, 2, 0.01);
  ASSERT_FALSE(points.empty());
  for (const ColoredPoint& p : points) {
    EXPECT_GE(p.position.x(), -0.01f);  // nothing from the left half
    EXPECT_NEAR(p.position.z(), 2.0f, 1e-4);
  }
  const fs::path ply = test::FreshDir("ply") / "map.ply";
  WritePly(ply, points);
  std::ifstream in(ply, std::ios::binary);
  std::string line, header;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  EXPECT_NE(header.find("element vertex " + std::to_string(points.size())), std::string::npos) << header;
  EXPECT_EQ(fs::file_size(ply), header.size() + std::string("end_header\n").size() + points.size() * 15);
}

TEST(OccupancyMap, AScanMarksItsEndVoxelsOccupiedTheRayFreeAndTheFileReadsBack) {
  OccupancyMap map(0.05);
  std::vector<ColoredPoint> wall;
  for (float x = -0.5f; x <= 0.5f; x += 0.01f) {
    for (float y = -0.5f; y <= 0.5f; y += 0.01f) wall.push_back({Eigen::Vector3f(x, y, 2.0f), cv::Vec3b(0, 0, 0)});
  }
  map.Insert(wall, Eigen::Isometry3d::Identity(), 5.0);
  EXPECT_GT(map.occupied_leaves(), 100u);
  const fs::path bt = test::FreshDir("bt") / "map.bt";
  map.WriteBinary(bt);
  octomap::OcTree tree(0.1);
  ASSERT_TRUE(tree.readBinary(bt.string()));
  EXPECT_DOUBLE_EQ(tree.getResolution(), 0.05);
  const octomap::OcTreeNode* hit = tree.search(0.0, 0.0, 2.01);
  const octomap::OcTreeNode* ray = tree.search(0.0, 0.0, 1.0);
  ASSERT_NE(hit, nullptr);
  ASSERT_NE(ray, nullptr);
  EXPECT_TRUE(tree.isNodeOccupied(hit));
  EXPECT_FALSE(tree.isNodeOccupied(ray));
  EXPECT_EQ(tree.search(0.0, 0.0, 3.0), nullptr);  // behind the wall: unknown
}

TEST(SlamStages, TableHasTheSixStagesAndTheTotalInHostAndFabricTime) {
  StageTimer timer;
  for (int f = 0; f < 2; ++f) {
    timer.Add(Stage::kDetection, 0.010);
    AccelRunStats sim;
    sim.backend = "sim";
    sim.fabric_cycles = 150000;  // 1 ms at 150 MHz
    sim.clock_hz = 150e6;
    timer.AddAccel(Stage::kDetection, sim, 0.010);
    timer.Add(Stage::kMatching, 0.004);
    timer.AddAccel(Stage::kMatching, AccelRunStats{}, 0.004);  // on software
    timer.Add(Stage::kLifting, 0.002);
    timer.Add(Stage::kMotion, 0.001);
    timer.AddTotal(0.020, 0.030);
    timer.EndFrame();
  }
  timer.Add(Stage::kGraph, 0.006);  // once, at the end
  timer.Add(Stage::kMap, 0.002);
  timer.AddTotal(0.008, 0.008);
  const StageTable sw = SoftwareTable(timer);
  EXPECT_DOUBLE_EQ(sw.stages[0].mean_seconds, 0.010);
  EXPECT_DOUBLE_EQ(sw.stages[static_cast<int>(Stage::kGraph)].mean_seconds, 0.003);
  EXPECT_DOUBLE_EQ(sw.total_seconds, 0.024);
  const StageTable acc = AcceleratedTable(timer, "ran on software");
  EXPECT_EQ(acc.stages[0].kind, TimeKind::kFabricSim);
  EXPECT_DOUBLE_EQ(acc.stages[0].mean_seconds, 0.001);
  EXPECT_EQ(acc.stages[1].kind, TimeKind::kNotAvailable);
  EXPECT_EQ(acc.total_kind, TimeKind::kNotAvailable);
  const std::string text = FormatStageTables({sw, acc});
  for (const char* stage : {"detection", "matching", "3-D lifting", "RANSAC motion", "graph optimisation", "map insertion", "total"}) {
    EXPECT_NE(text.find(stage), std::string::npos) << stage;
  }
  EXPECT_NE(text.find("10.000 [host-cpu]"), std::string::npos) << text;
  EXPECT_NE(text.find("1.000 [fabric-sim]"), std::string::npos) << text;
  const fs::path dir = test::FreshDir("stages");
  WriteStagesCsv(dir / "stages.csv", {sw, acc});
  WriteStagesJson(dir / "stages.json", {sw, acc}, "\"x\": 1");
  std::ifstream csv(dir / "stages.csv");
  std::stringstream all;
  all << csv.rdbuf();
  EXPECT_NE(all.str().find("software,detection,host-cpu,10.000,,"), std::string::npos) << all.str();
  EXPECT_NE(all.str().find("accelerated,detection,fabric-sim,1.000,10.00,"), std::string::npos) << all.str();
  EXPECT_NE(all.str().find("software,total,host-cpu,24.000"), std::string::npos) << all.str();
}

}  // namespace
}  // namespace covis::slam
