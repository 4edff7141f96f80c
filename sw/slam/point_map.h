#pragma once

#include <cstdint>
#include <filesystem>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "sw/slam/rgbd_camera.h"

namespace covis::slam {

struct ColoredPoint {
  Eigen::Vector3f position;
  cv::Vec3b bgr;
};

// A coloured point cloud thinned to one point per voxel (the mean position and colour of what fell into it).
class VoxelCloud {
 public:
  explicit VoxelCloud(double voxel);
  void Add(const Eigen::Vector3f& position, const cv::Vec3b& bgr);
  void Add(const std::vector<ColoredPoint>& points, const Eigen::Isometry3d& world_from_cloud);
  std::vector<ColoredPoint> Points() const;
  size_t size() const { return cells_.size(); }
  double voxel() const { return voxel_; }

 private:
  struct Cell {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d bgr = Eigen::Vector3d::Zero();
    int count = 0;
  };
  double voxel_;
  std::unordered_map<uint64_t, Cell> cells_;
};

// The valid depth of one frame as coloured points in the DEPTH camera frame, every `stride`-th pixel of the colour
// image (depth_in_color: MapDepthToColor), thinned to `voxel`.
std::vector<ColoredPoint> FrameCloud(const cv::Mat& depth_in_color, const cv::Mat& color, const RgbdCamera& camera,
                                     int stride, double voxel);

// Binary little-endian PLY with float x, y, z and uchar red, green, blue.
void WritePly(const std::filesystem::path& path, const std::vector<ColoredPoint>& points);

}  // namespace covis::slam
