#pragma once

#include <filesystem>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace covis::sfm {

// Pinhole camera with OpenCV distortion. Keypoints are undistorted once, right after detection, so everything
// downstream (geometry, PnP, bundle adjustment) works on an ideal pinhole model.
struct Camera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  cv::Mat distortion;  // empty or 1xN CV_64F (k1 k2 p1 p2 [k3 ...])
  int width = 0, height = 0;  // 0 = unknown (taken from the first image)

  cv::Mat K() const;
  bool HasDistortion() const;
  // Pixel -> undistorted pixel (identity without distortion).
  std::vector<cv::Point2f> Undistort(const std::vector<cv::Point2f>& pixels) const;
  Eigen::Vector2d Normalize(const cv::Point2f& undistorted_pixel) const {
    return {(undistorted_pixel.x - cx) / fx, (undistorted_pixel.y - cy) / fy};
  }
  // Camera-frame point (z > 0) -> undistorted pixel.
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const { return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy}; }
  void Check() const;  // throws InputError for non-positive focal lengths or a bad distortion vector
};

// KITTI calib.txt: intrinsics from the "P0:" row (3x4 projection of the left grey camera), no distortion.
Camera ReadKittiCalib(const std::filesystem::path& path);

// OpenCV FileStorage YAML/XML with camera_matrix (3x3) and optionally distortion_coefficients,
// image_width, image_height (the names of OpenCV's calibration sample).
Camera ReadOpenCvCalib(const std::filesystem::path& path);

// Dispatches on content: "P0:" -> KITTI, otherwise OpenCV FileStorage.
Camera ReadCalibration(const std::filesystem::path& path);

}  // namespace covis::sfm
