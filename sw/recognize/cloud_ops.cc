#include <string>

#include <pcl/kdtree/kdtree_flann.h>

#include "sw/core/error.h"
#include "sw/recognize/cloud.h"
#include "sw/recognize/pcl_stages.h"

namespace covis {

Cloud RemovePointsNear(const Cloud& cloud, const Cloud& region, double radius) {
  if (!(radius > 0)) throw InputError("RemovePointsNear: radius must be > 0 (got " + std::to_string(radius) + ")");
  if (region.empty()) return cloud;
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(recognize_detail::ToPcl(region));
  Cloud out;
  out.source_width = cloud.source_width;  // the kept points keep their pixels in the same grid
  out.source_height = cloud.source_height;
  out.source_points = cloud.source_points;
  pcl::Indices idx(1);
  std::vector<float> d2(1);
  const float r2 = static_cast<float>(radius * radius);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    if (tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, idx, d2) == 1 && d2[0] < r2) continue;
    out.points.push_back(p);
    if (cloud.has_colors()) out.colors.push_back(cloud.colors[i]);
    if (!cloud.pixels.empty()) out.pixels.push_back(cloud.pixels[i]);
  }
  if (out.empty()) throw InputError("RemovePointsNear: no point is left");
  return out;
}

}  // namespace covis
