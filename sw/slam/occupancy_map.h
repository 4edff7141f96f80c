#pragma once

#include <filesystem>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "sw/slam/point_map.h"

namespace octomap {
class OcTree;
}

namespace covis::slam {

// A probabilistic occupancy map (OctoMap, Hornung et al. 2013): every inserted scan marks the voxels its rays cross
// as free and the voxels they end in as occupied.
class OccupancyMap {
 public:
  explicit OccupancyMap(double resolution);  // metres per leaf voxel
  ~OccupancyMap();
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  // `points` in the sensor frame `world_from_sensor` maps into the world; rays longer than max_range are cut there.
  void Insert(const std::vector<ColoredPoint>& points, const Eigen::Isometry3d& world_from_sensor, double max_range);
  // OctoMap's binary format (.bt: maximum-likelihood occupancy, readable by octovis and octomap::OcTree::readBinary).
  void WriteBinary(const std::filesystem::path& path);
  size_t leaves() const;
  size_t occupied_leaves() const;

 private:
  std::unique_ptr<octomap::OcTree> tree_;
};

}  // namespace covis::slam
