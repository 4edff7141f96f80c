#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace covis::sfm {

// World-to-camera rigid motion: x_cam = R x_world + t.
struct Pose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  Eigen::Vector3d Center() const { return -R.transpose() * t; }
  Eigen::Vector3d Apply(const Eigen::Vector3d& X) const { return R * X + t; }
  Pose Inverse() const { return {R.transpose(), -R.transpose() * t}; }
  Pose operator*(const Pose& o) const { return {R * o.R, R * o.t + t}; }
  Eigen::Matrix<double, 3, 4> Matrix() const {
    Eigen::Matrix<double, 3, 4> m;
    m << R, t;
    return m;
  }
};

// Detected features of one image, undistorted once.
struct Features {
  std::vector<cv::KeyPoint> keypoints;     // as detected (distorted pixels)
  std::vector<cv::Point2f> pixels;         // undistorted pixels
  std::vector<Eigen::Vector2d> normalized; // K^-1 * undistorted pixel
  cv::Mat descriptors;                     // CV_8U, one row per keypoint
};

struct Observation {
  int keyframe;
  int keypoint;
};

struct MapPoint {
  Eigen::Vector3d X;
  cv::Mat descriptor;  // 1 row: of the latest observation (the view most like the next frames)
  std::vector<Observation> observations;
  bool bad = false;
};

struct Keyframe {
  int frame;  // sequence index
  Pose pose;
  Features features;
  std::vector<int> point_of;  // per keypoint: map point id or -1
};

struct Map {
  std::vector<Keyframe> keyframes;
  std::vector<MapPoint> points;
  int Observe(int point, int keyframe, int keypoint) {
    points[point].observations.push_back({keyframe, keypoint});
    keyframes[keyframe].point_of[keypoint] = point;
    points[point].descriptor = keyframes[keyframe].features.descriptors.row(keypoint);
    return point;
  }
  int AddPoint(const Eigen::Vector3d& X) {
    MapPoint p;
    p.X = X;
    points.push_back(std::move(p));
    return static_cast<int>(points.size()) - 1;
  }
};

}  // namespace covis::sfm
