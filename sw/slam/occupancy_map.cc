#include "sw/slam/occupancy_map.h"

#include <ostream>

#include <octomap/OcTree.h>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"

namespace covis::slam {

OccupancyMap::OccupancyMap(double resolution) {
  if (!(resolution > 0)) throw InputError("occupancy map: resolution must be positive");
  tree_ = std::make_unique<octomap::OcTree>(resolution);
}

OccupancyMap::~OccupancyMap() = default;

void OccupancyMap::Insert(const std::vector<ColoredPoint>& points, const Eigen::Isometry3d& world_from_sensor, double max_range) {
  octomap::Pointcloud cloud;
  cloud.reserve(points.size());
  const Eigen::Isometry3f t = world_from_sensor.cast<float>();
  for (const ColoredPoint& p : points) {
    const Eigen::Vector3f w = t * p.position;
    cloud.push_back(w.x(), w.y(), w.z());
  }
  const Eigen::Vector3d o = world_from_sensor.translation();
  // discretize: one ray per end voxel instead of per point (points are far denser than the voxels).
  tree_->insertPointCloud(cloud, octomap::point3d(static_cast<float>(o.x()), static_cast<float>(o.y()), static_cast<float>(o.z())),
                          max_range, /*lazy_eval=*/false, /*discretize=*/true);
}

void OccupancyMap::WriteBinary(const std::filesystem::path& path) {
  tree_->updateInnerOccupancy();
  tree_->toMaxLikelihood();
  tree_->prune();
  // The header OcTree::writeBinary writes, then its node data; written here because the library's own writer
  // prints a progress line on stderr.
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "# Octomap OcTree binary file\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
        << "id " << tree_->getTreeType() << "\nsize " << tree_->size() << "\nres " << tree_->getResolution() << "\ndata\n";
    tree_->writeBinaryData(out);
  });
}

size_t OccupancyMap::leaves() const { return tree_->getNumLeafNodes(); }

size_t OccupancyMap::occupied_leaves() const {
  size_t n = 0;
  for (auto it = tree_->begin_leafs(); it != tree_->end_leafs(); ++it) n += tree_->isNodeOccupied(*it);
  return n;
}

}  // namespace covis::slam
