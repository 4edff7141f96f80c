#pragma once

#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace covis::slam {

// A pinhole camera without distortion (the Kinect's colour and depth images are used as the sensor delivers them).
struct PinholeIntrinsics {
  double fx = 525.0, fy = 525.0, cx = 319.5, cy = 239.5;  // the TUM benchmark's default for registered Kinect data
  int width = 640, height = 480;

  Eigen::Vector3d Ray(double u, double v) const { return {(u - cx) / fx, (v - cy) / fy, 1.0}; }
  Eigen::Vector2d Project(const Eigen::Vector3d& p) const { return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy}; }
  bool Inside(double u, double v) const { return u >= 0 && v >= 0 && u <= width - 1 && v <= height - 1; }
  bool operator==(const PinholeIntrinsics&) const = default;
  // InputError naming `what` and the field: non-positive or non-finite focal lengths, a principal point outside
  // the image, image sides outside 1..16384.
  void Check(const std::string& what) const;
};

// "fx,fy,cx,cy" or "fx,fy,cx,cy,width,height"; InputError naming `option` otherwise.
PinholeIntrinsics ParseIntrinsics(const std::string& text, const std::string& option);

// The RGB-D sensor: a colour camera and a depth camera with their own intrinsics and the rigid transform between
// them. Poses of the pipeline are those of the DEPTH camera (the camera whose depth makes the 3-D points, and the
// one KinectFusion-style ground truth such as 7-Scenes' refers to). When the two cameras coincide (TUM data, whose
// depth the driver registered to colour) the mapping between them is the identity.
struct RgbdCamera {
  PinholeIntrinsics color;
  PinholeIntrinsics depth;
  // x_color = color_from_depth * x_depth. 7-Scenes publishes no colour calibration: the identity (both optical
  // centres at one point) is the assumption there, with the different focal lengths mapped through the depth camera.
  Eigen::Isometry3d color_from_depth = Eigen::Isometry3d::Identity();
  double depth_scale = 5000.0;  // stored value / depth_scale = metres (TUM 5000, 7-Scenes 1000)
  // Depth outside [min_depth, max_depth] metres is invalid. 0.3 m is below the Kinect's near limit; beyond 5 m the
  // depth noise (1.425e-3 z^2, Khoshelham & Elberink 2012: 3.6 cm at 5 m) exceeds the 3 cm inlier threshold of the
  // motion estimate, so such points could not be told from outliers.
  double min_depth = 0.3, max_depth = 5.0;

  // True when colour and depth pixels coincide (same intrinsics and size, identity transform): depth is then used
  // as it is, without mapping.
  bool Registered() const;
  void Check() const;
};

}  // namespace covis::slam
