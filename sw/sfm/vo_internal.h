#pragma once
// Shared by the files that implement VisualOdometry; not part of its interface.

#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "sw/sfm/camera.h"
#include "sw/sfm/map.h"

namespace covis::sfm::vo_detail {

// Pixel distance between the projection of X with `pose` and `px`; infinite behind the camera.
inline double ReprojectionPx(const Camera& cam, const Pose& pose, const Eigen::Vector3d& X, const cv::Point2f& px) {
  const Eigen::Vector3d p = pose.Apply(X);
  if (p.z() <= 0) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d uv = cam.Project(p);
  return std::hypot(uv.x() - px.x, uv.y() - px.y);
}

// The rows `rows` of `descriptors`, in that order.
inline cv::Mat DescriptorRows(const cv::Mat& descriptors, const std::vector<int>& rows) {
  cv::Mat m(static_cast<int>(rows.size()), descriptors.cols, descriptors.type());
  for (size_t k = 0; k < rows.size(); ++k) descriptors.row(rows[k]).copyTo(m.row(static_cast<int>(k)));
  return m;
}

}  // namespace covis::sfm::vo_detail
