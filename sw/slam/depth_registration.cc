#include "sw/slam/depth_registration.h"

#include <cmath>
#include <limits>

namespace covis::slam {

cv::Mat MapDepthToColor(const cv::Mat& depth, const RgbdCamera& camera) {
  CV_Assert(depth.type() == CV_32FC1);
  if (camera.Registered()) return depth;
  const PinholeIntrinsics& kd = camera.depth;
  const PinholeIntrinsics& kc = camera.color;
  cv::Mat out(kc.height, kc.width, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  const Eigen::Matrix3d r = camera.color_from_depth.rotation();
  const Eigen::Vector3d t = camera.color_from_depth.translation();
  for (int v = 0; v < depth.rows; ++v) {
    const float* row = depth.ptr<float>(v);
    const double y = (v - kd.cy) / kd.fy;
    for (int u = 0; u < depth.cols; ++u) {
      const float z = row[u];
      if (!std::isfinite(z)) continue;
      const Eigen::Vector3d p = r * Eigen::Vector3d(z * (u - kd.cx) / kd.fx, z * y, z) + t;
      if (!(p.z() > 0)) continue;
      const int uc = static_cast<int>(std::lround(kc.fx * p.x() / p.z() + kc.cx));
      const int vc = static_cast<int>(std::lround(kc.fy * p.y() / p.z() + kc.cy));
      if (uc < 0 || vc < 0 || uc >= kc.width || vc >= kc.height) continue;
      float& cell = out.at<float>(vc, uc);
      const float zc = static_cast<float>(p.z());
      if (!(cell <= zc)) cell = zc;  // NaN compares false: the first surface fills the cell
    }
  }
  return out;
}

}  // namespace covis::slam
