#pragma once

#include <opencv2/core.hpp>

#include "sw/slam/rgbd_camera.h"

namespace covis::slam {

// Depth seen from the colour camera: every valid depth pixel is lifted with the depth intrinsics, moved by
// color_from_depth and projected with the colour intrinsics; each colour pixel keeps the nearest surface (z-buffer).
// Returns CV_32FC1 of the colour image's size holding the colour-frame z in metres, NaN where no depth pixel
// lands (outside the depth camera's field of view, holes, occlusions). For a registered camera this is `depth`
// itself. `depth` is the DepthToMetres image of the depth camera.
cv::Mat MapDepthToColor(const cv::Mat& depth, const RgbdCamera& camera);

// How well depth and colour line up under the camera model: the mean grey-level gradient (Sobel magnitude of the
// slightly blurred colour image) at the colour pixels where the depth's silhouettes land (depth pixels with a
// neighbour 10 % farther away), and the image's mean gradient for scale. A mapping that puts the silhouettes on the
// objects' outlines scores several times the mean; a misregistered one drifts towards it.
struct RegistrationCheck {
  double silhouette_gradient = 0;
  double mean_gradient = 0;
  int silhouette_pixels = 0;
};
RegistrationCheck CheckRegistration(const cv::Mat& depth, const cv::Mat& gray, const RgbdCamera& camera);

}  // namespace covis::slam
