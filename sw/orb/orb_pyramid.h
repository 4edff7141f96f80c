#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "sw/orb/orb_options.h"

namespace covis {

// Level 0 is the image itself (shared, not copied); level k is ResizeLinearExact(level k-1, OrbLevelSizes()[k]),
// chained like cv::ORB. Throws InputError for a non-CV_8UC1 image or one too small for the levels requested.
std::vector<cv::Mat> BuildOrbPyramid(const cv::Mat& gray, const OrbOptions& options);

// The mask pyramid cv::ORB uses: level 0 is the mask, level k the linear resize of level k-1 with every value below
// 255 set to 0 (cv::ORB's threshold(254, TOZERO)); a corner is kept where its level's mask is non-zero. Uses the same
// exact linear resize as the image pyramid (cv::ORB uses INTER_LINEAR there, which can differ by one at the mask's
// edges). Empty mask -> empty vector.
std::vector<cv::Mat> BuildOrbMaskPyramid(const cv::Mat& mask, const OrbOptions& options);

}  // namespace covis
