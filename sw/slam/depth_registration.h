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

}  // namespace covis::slam
