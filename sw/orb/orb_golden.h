#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/fast/fast9.h"
#include "sw/orb/orb_options.h"
#include "sw/orb/orientation.h"

namespace covis {

// One ORB keypoint of the golden model, all integer, in the coordinates of its pyramid level.
struct OrbKeypoint {
  int32_t level = 0;
  int32_t x = 0;
  int32_t y = 0;
  uint8_t fast_score = 0;
  int64_t harris = 0;  // HarrisScore(): 25(ab - c^2) - (a + b)^2
  OrbMoments moments;
  int32_t angle_bin = 0;  // QuantizeOrbAngle(moments)

  friend bool operator==(const OrbKeypoint& p, const OrbKeypoint& q) {
    return p.level == q.level && p.x == q.x && p.y == q.y && p.fast_score == q.fast_score && p.harris == q.harris &&
           p.moments.m10 == q.moments.m10 && p.moments.m01 == q.moments.m01 && p.angle_bin == q.angle_bin;
  }
};

// The complete output of the ORB kernel for one image: keypoints by level ascending, raster order within a level,
// and row i of `descriptors` (N x 32, CV_8U) for keypoints[i].
struct OrbFeatures {
  std::vector<OrbKeypoint> keypoints;
  cv::Mat descriptors;
};

// Phase "detect" (streaming, fabric): FAST-9 + NMS corners of one level (== cv::FAST on the level), kept if
// edge <= x < w - edge, edge <= y < h - edge and, with a mask, level_mask(y, x) != 0. Raster order.
std::vector<FastCorner> DetectOrbLevelCorners(const cv::Mat& level, const cv::Mat& level_mask, const OrbOptions& options);

// Phase "select" (ARM): cv::ORB's choice among a level's corners: retainBest(2 * budget) by FAST score, Harris on
// those, retainBest(budget) by Harris (ties at either cut keep more). Returns the kept corners in raster order with
// fast_score and harris set (moments and angle not yet).
std::vector<OrbKeypoint> SelectOrbLevelKeypoints(const cv::Mat& level, int level_index,
                                                 const std::vector<FastCorner>& corners, int budget);

// Phase "orient": moments and angle bin of every keypoint on its (unblurred) level.
void OrientOrbKeypoints(const cv::Mat& level, std::vector<OrbKeypoint>* keypoints);

// Phase "describe": steered BRIEF on the blurred level (GaussianBlur7 of the level) for keypoints[begin, end),
// written to rows [begin, end) of `descriptors` (pre-allocated N x 32 CV_8U).
void DescribeOrbKeypoints(const cv::Mat& blurred, const std::vector<OrbKeypoint>& keypoints, int begin, int end,
                          cv::Mat* descriptors);

// The whole golden model: pyramid, then per level detect, select, orient, blur, describe. `mask` is empty or a
// CV_8UC1 Mat of the image's size. Throws InputError for bad input.
OrbFeatures ExtractOrbGolden(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options);

// Descriptors for keypoints that come from elsewhere (level, x, y and angle_bin set; fast_score, harris and
// moments untouched): the descriptor engine alone. Keypoints whose 37x37 patch does not fit inside their level are
// dropped (cv::ORB drops keypoints too close to the border as well); the kept ones come back in input order.
OrbFeatures DescribeOrbGolden(const cv::Mat& gray, const std::vector<OrbKeypoint>& keypoints,
                              const OrbOptions& options);

}  // namespace covis
