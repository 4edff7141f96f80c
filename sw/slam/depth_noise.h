#pragma once

#include <Eigen/Core>

#include "sw/slam/rgbd_camera.h"

namespace covis::slam {

// The measurement noise of a keypoint lifted to 3-D with a structured-light (Kinect v1) depth camera.
// Axial: sigma_z = depth_coefficient * z^2 (metres), the disparity-quantisation model of Khoshelham & Elberink
// (Sensors 2012), 1.425e-3 for the Kinect: 1.4 mm at 1 m, 5.7 mm at 2 m, 3.6 cm at 5 m.
// Lateral: the keypoint's position error, pixel_sigma image pixels at pyramid level 0, growing with the level's
// scale (a keypoint found at level l is localised to 1.2^l pixels), seen at depth z: sigma_xy = z * sigma_px / f.
struct DepthNoiseModel {
  double depth_coefficient = 1.425e-3;
  double pixel_sigma = 1.0;
  double DepthSigma(double z) const { return depth_coefficient * z * z; }
  // Covariance of the point z * (x_n, y_n, 1) (camera frame), with (x_n, y_n) the normalised coordinates of a
  // pixel of `camera` and `level_scale` the pyramid scale of the keypoint.
  Eigen::Matrix3d PointCovariance(const Eigen::Vector3d& point, const PinholeIntrinsics& camera, double level_scale) const;
  void Check() const;
};

}  // namespace covis::slam
