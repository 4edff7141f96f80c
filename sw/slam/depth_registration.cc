#include "sw/slam/depth_registration.h"

#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace covis::slam {

cv::Mat MapDepthToColor(const cv::Mat& depth, const RgbdCamera& camera) {
  CV_Assert(depth.type() == CV_32FC1);
  if (camera.Registered()) return depth;
  const PinholeIntrinsics& kd = camera.depth;
  const PinholeIntrinsics& kc = camera.color;
  cv::Mat out(kc.height, kc.width, CV_32FC1, cv::Scalar(std::numeric_limits<float>::quiet_NaN()));
  // p_color = z * (x R.col(0) + y R.col(1) + R.col(2)) + t, with (x, y) the depth pixel's normalised coordinates:
  // the ray part is split into a per-column and a per-row term.
  const Eigen::Matrix3f r = camera.color_from_depth.rotation().cast<float>();
  const Eigen::Vector3f t = camera.color_from_depth.translation().cast<float>();
  std::vector<Eigen::Vector3f> column(static_cast<size_t>(depth.cols));
  for (int u = 0; u < depth.cols; ++u) column[static_cast<size_t>(u)] = static_cast<float>((u - kd.cx) / kd.fx) * r.col(0);
  const float fx = static_cast<float>(kc.fx), fy = static_cast<float>(kc.fy), cx = static_cast<float>(kc.cx), cy = static_cast<float>(kc.cy);
  for (int v = 0; v < depth.rows; ++v) {
    const float* row = depth.ptr<float>(v);
    const Eigen::Vector3f row_ray = static_cast<float>((v - kd.cy) / kd.fy) * r.col(1) + r.col(2);
    for (int u = 0; u < depth.cols; ++u) {
      const float z = row[u];
      if (!(z > 0)) continue;  // NaN: no depth
      const Eigen::Vector3f p = z * (column[static_cast<size_t>(u)] + row_ray) + t;
      if (!(p.z() > 0)) continue;
      const float inv = 1.0f / p.z();
      const float uf = fx * p.x() * inv + cx + 0.5f, vf = fy * p.y() * inv + cy + 0.5f;
      if (!(uf >= 0 && vf >= 0 && uf < static_cast<float>(kc.width) && vf < static_cast<float>(kc.height))) continue;
      float& cell = out.at<float>(static_cast<int>(vf), static_cast<int>(uf));
      if (!(cell <= p.z())) cell = p.z();  // NaN compares false: the first surface fills the cell
    }
  }
  return out;
}

RegistrationCheck CheckRegistration(const cv::Mat& depth, const cv::Mat& gray, const RgbdCamera& camera) {
  CV_Assert(depth.type() == CV_32FC1 && gray.type() == CV_8UC1);
  cv::Mat smooth, gx, gy, magnitude;
  gray.convertTo(smooth, CV_32F);
  cv::GaussianBlur(smooth, smooth, cv::Size(5, 5), 1.0);
  cv::Sobel(smooth, gx, CV_32F, 1, 0);
  cv::Sobel(smooth, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, magnitude);
  RegistrationCheck out;
  out.mean_gradient = cv::mean(magnitude)[0];
  const PinholeIntrinsics& kd = camera.depth;
  const PinholeIntrinsics& kc = camera.color;
  double sum = 0;
  for (int v = 1; v + 1 < depth.rows; ++v) {
    for (int u = 1; u + 1 < depth.cols; ++u) {
      const float z = depth.at<float>(v, u);
      if (!(z > 0)) continue;
      bool silhouette = false;
      for (const float n : {depth.at<float>(v, u - 1), depth.at<float>(v, u + 1), depth.at<float>(v - 1, u), depth.at<float>(v + 1, u)}) {
        silhouette = silhouette || n > 1.1f * z;  // NaN neighbours (no depth) compare false
      }
      if (!silhouette) continue;
      const Eigen::Vector3d p = camera.color_from_depth * (static_cast<double>(z) * kd.Ray(u, v));
      if (!(p.z() > 0)) continue;
      const Eigen::Vector2d uv = kc.Project(p);
      const int uc = static_cast<int>(std::lround(uv.x())), vc = static_cast<int>(std::lround(uv.y()));
      if (uc < 0 || vc < 0 || uc >= magnitude.cols || vc >= magnitude.rows) continue;
      sum += magnitude.at<float>(vc, uc);
      ++out.silhouette_pixels;
    }
  }
  out.silhouette_gradient = out.silhouette_pixels > 0 ? sum / out.silhouette_pixels : 0;
  return out;
}

}  // namespace covis::slam
