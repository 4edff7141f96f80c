#include "sw/slam/point_map.h"

#include <cmath>
#include <ostream>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"

namespace covis::slam {
namespace {

// 21 bits per axis: +-2^20 voxels, 10 km at 1 cm.
uint64_t VoxelKey(const Eigen::Vector3f& p, double voxel) {
  const auto axis = [voxel](float x) {
    return static_cast<uint64_t>(static_cast<int64_t>(std::floor(x / voxel)) + (int64_t{1} << 20)) & ((uint64_t{1} << 21) - 1);
  };
  return axis(p.x()) | axis(p.y()) << 21 | axis(p.z()) << 42;
}

}  // namespace

VoxelCloud::VoxelCloud(double voxel) : voxel_(voxel) {
  if (!(voxel > 0)) throw InputError("voxel size must be positive");
}

void VoxelCloud::Add(const Eigen::Vector3f& position, const cv::Vec3b& bgr) {
  Cell& c = cells_[VoxelKey(position, voxel_)];
  c.sum += position.cast<double>();
  c.bgr += Eigen::Vector3d(bgr[0], bgr[1], bgr[2]);
  ++c.count;
}

void VoxelCloud::Add(const std::vector<ColoredPoint>& points, const Eigen::Isometry3d& world_from_cloud) {
  const Eigen::Isometry3f t = world_from_cloud.cast<float>();
  for (const ColoredPoint& p : points) Add(t * p.position, p.bgr);
}

std::vector<ColoredPoint> VoxelCloud::Points() const {
  std::vector<ColoredPoint> out;
  out.reserve(cells_.size());
  for (const auto& [key, c] : cells_) {
    const Eigen::Vector3d mean = c.sum / c.count;
    const Eigen::Vector3d bgr = c.bgr / c.count;
    out.push_back({mean.cast<float>(), cv::Vec3b(static_cast<uint8_t>(std::lround(bgr.x())), static_cast<uint8_t>(std::lround(bgr.y())),
                                                 static_cast<uint8_t>(std::lround(bgr.z())))});
  }
  return out;
}

std::vector<ColoredPoint> FrameCloud(const cv::Mat& depth_in_color, const cv::Mat& color, const RgbdCamera& camera,
                                     int stride, double voxel) {
  CV_Assert(depth_in_color.type() == CV_32FC1 && color.type() == CV_8UC3 && depth_in_color.size() == color.size());
  if (stride < 1) throw InputError("map: pixel stride must be >= 1");
  const Eigen::Isometry3f depth_from_color = camera.color_from_depth.inverse().cast<float>();
  VoxelCloud cloud(voxel);
  for (int v = 0; v < depth_in_color.rows; v += stride) {
    const float* z = depth_in_color.ptr<float>(v);
    const cv::Vec3b* c = color.ptr<cv::Vec3b>(v);
    for (int u = 0; u < depth_in_color.cols; u += stride) {
      if (!std::isfinite(z[u])) continue;
      const Eigen::Vector3f in_color = (z[u] * camera.color.Ray(u, v)).cast<float>();
      cloud.Add(depth_from_color * in_color, c[u]);
    }
  }
  return cloud.Points();
}

void WritePly(const std::filesystem::path& path, const std::vector<ColoredPoint>& points) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << "ply\nformat binary_little_endian 1.0\nelement vertex " << points.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
    for (const ColoredPoint& p : points) {
      const float xyz[3] = {p.position.x(), p.position.y(), p.position.z()};
      const uint8_t rgb[3] = {p.bgr[2], p.bgr[1], p.bgr[0]};
      out.write(reinterpret_cast<const char*>(xyz), sizeof(xyz));
      out.write(reinterpret_cast<const char*>(rgb), sizeof(rgb));
    }
  });
}

}  // namespace covis::slam
