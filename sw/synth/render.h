#pragma once

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "sw/synth/scene.h"

namespace covis::synth {

struct Intrinsics {
  int width = 640, height = 480;
  double fx = 525, fy = 525, cx = 319.5, cy = 239.5;  // the usual TUM/Kinect assumption
};

struct View {
  cv::Mat gray;   // CV_8UC1
  cv::Mat color;  // CV_8UC3 (BGR)
  cv::Mat depth;  // CV_32F, z-depth in metres (0 = nothing hit)
};

// Ray casts every pixel against the scene's quads (2x2 supersampling for anti-aliasing; depth from the pixel
// centre). `camera_to_world` maps camera coordinates (x right, y down, z forward) to the world.
View Render(const Scene& scene, const Intrinsics& intrinsics, const Eigen::Isometry3d& camera_to_world);

}  // namespace covis::synth
