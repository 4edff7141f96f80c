#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "sw/slam/depth_noise.h"
#include "sw/slam/rgbd_camera.h"

namespace covis::slam {

struct LiftingOptions {
  // A keypoint's depth must agree with every valid depth within this many pixels of it: keypoints on an object's
  // silhouette mix foreground and background depth (and a colour/depth misregistration of a pixel or two moves them
  // across the edge), so their 3-D position is not a property of the surface.
  int window_radius = 2;
  // Largest relative depth difference inside the window: a surface seen up to 80 degrees off its normal changes depth
  // by under 2.5 % over 2 px at 525 px focal length; a step between two objects is larger.
  double max_relative_step = 0.03;
  // Pyramid scale between ORB levels (the keypoint's lateral noise grows with its level).
  double level_scale_factor = 1.2;
  DepthNoiseModel noise;
  void Check() const;
};

// The keypoints of one frame that have a valid depth, with their 3-D points in the DEPTH camera frame (the frame
// poses refer to) and the points' covariances there.
struct LiftedFeatures {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;  // one row per kept keypoint
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Matrix3d> covariances;
  int detected = 0;     // keypoints before lifting
  size_t size() const { return points.size(); }
};

// Lifts every keypoint whose depth (depth_in_color: MapDepthToColor) is valid at its pixel and consistent over the
// window; the others are dropped (no depth, NaN, out of range, a depth edge). Keypoint positions are colour pixels.
LiftedFeatures LiftFeatures(const std::vector<cv::KeyPoint>& keypoints, const cv::Mat& descriptors,
                            const cv::Mat& depth_in_color, const RgbdCamera& camera, const LiftingOptions& options);

}  // namespace covis::slam
