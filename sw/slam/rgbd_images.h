#pragma once

#include <opencv2/core.hpp>

#include "sw/slam/rgbd_camera.h"
#include "sw/slam/rgbd_list.h"

namespace covis::slam {

// The images of one RGB-D frame, checked against the camera.
struct RgbdImages {
  cv::Mat color;   // CV_8UC3, BGR (a grey colour image is expanded)
  cv::Mat gray;    // CV_8UC1
  cv::Mat raw_depth;  // CV_16UC1 as stored (DepthToMetres converts it)
};

// Stored depth -> metres. 0 and 65535 (the Kinect's and 7-Scenes' "no return" codes) and values outside
// [min_depth, max_depth] become NaN, never 0: a 0 would lift to a point at the camera centre.
cv::Mat DepthToMetres(const cv::Mat& raw_depth, const RgbdCamera& camera);

// Reads and checks the two images of `entry`. InputError naming the file for: an unreadable file; a colour image
// that is not 8-bit with 1, 3 or 4 channels; a depth image that is not 16-bit unsigned single-channel (8-bit depth
// has lost its range; float depth carries no depth scale: both are refused with what was found); an image whose
// size differs from the camera's (colour and depth intrinsics each declare one).
RgbdImages LoadRgbdImages(const RgbdEntry& entry, const RgbdCamera& camera);

// The same checks on images already in memory (`what` names them in messages).
RgbdImages MakeRgbdImages(const cv::Mat& color, const cv::Mat& raw_depth, const RgbdCamera& camera, const std::string& what);

}  // namespace covis::slam
