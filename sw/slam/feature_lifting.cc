#include "sw/slam/feature_lifting.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sw/core/error.h"

namespace covis::slam {

void LiftingOptions::Check() const {
  if (window_radius < 0 || window_radius > 16) throw InputError("lifting: window_radius must be in 0..16");
  if (!(max_relative_step > 0 && max_relative_step < 1)) throw InputError("lifting: max_relative_step must be in (0, 1)");
  if (!(level_scale_factor >= 1)) throw InputError("lifting: level_scale_factor must be >= 1");
  noise.Check();
}

namespace {

// The depth at (u, v) when it is valid and every valid depth of the window agrees with it; NaN otherwise.
float ConsistentDepth(const cv::Mat& depth, int u, int v, int radius, double max_step) {
  const float z = depth.at<float>(v, u);
  if (!std::isfinite(z)) return z;
  const float limit = static_cast<float>(max_step) * z;
  for (int y = std::max(0, v - radius); y <= std::min(depth.rows - 1, v + radius); ++y) {
    const float* row = depth.ptr<float>(y);
    for (int x = std::max(0, u - radius); x <= std::min(depth.cols - 1, u + radius); ++x) {
      if (std::isfinite(row[x]) && std::fabs(row[x] - z) > limit) return std::numeric_limits<float>::quiet_NaN();
    }
  }
  return z;
}

}  // namespace

LiftedFeatures LiftFeatures(const std::vector<cv::KeyPoint>& keypoints, const cv::Mat& descriptors,
                            const cv::Mat& depth_in_color, const RgbdCamera& camera, const LiftingOptions& options) {
  CV_Assert(depth_in_color.type() == CV_32FC1);
  CV_Assert(descriptors.rows == static_cast<int>(keypoints.size()));
  LiftedFeatures out;
  out.detected = static_cast<int>(keypoints.size());
  std::vector<int> kept;
  const Eigen::Isometry3d depth_from_color = camera.color_from_depth.inverse();
  const Eigen::Matrix3d r = depth_from_color.rotation();
  for (size_t i = 0; i < keypoints.size(); ++i) {
    const cv::KeyPoint& kp = keypoints[i];
    const int u = static_cast<int>(std::lround(kp.pt.x)), v = static_cast<int>(std::lround(kp.pt.y));
    if (u < 0 || v < 0 || u >= depth_in_color.cols || v >= depth_in_color.rows) continue;
    const float z = ConsistentDepth(depth_in_color, u, v, options.window_radius, options.max_relative_step);
    if (!std::isfinite(z)) continue;
    const Eigen::Vector3d in_color = static_cast<double>(z) * camera.color.Ray(kp.pt.x, kp.pt.y);
    const double level_scale = std::pow(options.level_scale_factor, std::max(0, kp.octave));
    // The axial noise belongs to the depth camera's ray; for cameras a few centimetres apart the two rays are
    // within a degree of each other, so the colour ray carries it.
    const Eigen::Matrix3d cov = options.noise.PointCovariance(in_color, camera.color, level_scale);
    out.points.push_back(depth_from_color * in_color);
    out.covariances.push_back(r * cov * r.transpose());
    out.keypoints.push_back(kp);
    kept.push_back(static_cast<int>(i));
  }
  out.descriptors.create(static_cast<int>(kept.size()), descriptors.cols, descriptors.type());
  for (size_t k = 0; k < kept.size(); ++k) descriptors.row(kept[k]).copyTo(out.descriptors.row(static_cast<int>(k)));
  return out;
}

}  // namespace covis::slam
