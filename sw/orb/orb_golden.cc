#include "sw/orb/orb_golden.h"

#include <algorithm>
#include <string>

#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/harris_score.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/retain_best.h"
#include "sw/orb/steered_brief.h"

namespace covis {

std::vector<FastCorner> DetectOrbLevelCorners(const cv::Mat& level, const cv::Mat& level_mask,
                                              const OrbOptions& options) {
  std::vector<FastCorner> kept;
  const int edge = options.edge_threshold;
  if (level.cols <= 2 * edge || level.rows <= 2 * edge) return kept;
  const std::vector<FastCorner> corners = DetectFast9(level, FastOptions{options.fast_threshold});
  kept.reserve(corners.size());
  for (const FastCorner& c : corners) {
    if (c.x < edge || c.x >= level.cols - edge || c.y < edge || c.y >= level.rows - edge) continue;
    if (!level_mask.empty() && level_mask.at<uint8_t>(c.y, c.x) == 0) continue;
    kept.push_back(c);
  }
  return kept;
}

std::vector<OrbKeypoint> SelectOrbLevelKeypoints(const cv::Mat& level, int level_index,
                                                 const std::vector<FastCorner>& corners, int budget) {
  std::vector<int64_t> scores(corners.size());
  for (size_t i = 0; i < corners.size(); ++i) scores[i] = corners[i].score;
  const std::vector<int> by_fast = RetainBest(scores, 2 * budget);
  std::vector<int64_t> harris(by_fast.size());
  for (size_t i = 0; i < by_fast.size(); ++i) {
    const FastCorner& c = corners[by_fast[i]];
    harris[i] = HarrisScore(level, c.x, c.y);
  }
  const std::vector<int> by_harris = RetainBest(harris, budget);
  std::vector<OrbKeypoint> keypoints;
  keypoints.reserve(by_harris.size());
  for (int i : by_harris) {  // ascending indices of ascending indices: still raster order
    const FastCorner& c = corners[by_fast[i]];
    OrbKeypoint kp;
    kp.level = level_index;
    kp.x = c.x;
    kp.y = c.y;
    kp.fast_score = c.score;
    kp.harris = harris[i];
    keypoints.push_back(kp);
  }
  return keypoints;
}

void OrientOrbKeypoints(const cv::Mat& level, std::vector<OrbKeypoint>* keypoints) {
  for (OrbKeypoint& kp : *keypoints) {
    kp.moments = IntensityMoments(level, kp.x, kp.y);
    kp.angle_bin = QuantizeOrbAngle(kp.moments.m10, kp.moments.m01);
  }
}

void DescribeOrbKeypoints(const cv::Mat& blurred, const std::vector<OrbKeypoint>& keypoints, int begin, int end,
                          cv::Mat* descriptors) {
  if (begin >= end) return;
  const SteeredBriefOffsets offsets = MakeSteeredBriefOffsets(static_cast<int>(blurred.step));
  for (int i = begin; i < end; ++i) {
    const OrbKeypoint& kp = keypoints[i];
    ComputeSteeredBrief(blurred, offsets, kp.x, kp.y, kp.angle_bin, descriptors->ptr<uint8_t>(i));
  }
}

OrbFeatures ExtractOrbGolden(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options) {
  options.Check();
  CheckGray8(gray, "ORB input");
  if (!mask.empty()) {
    CheckGray8(mask, "ORB mask");
    if (mask.size() != gray.size()) {
      throw InputError("ORB mask is " + std::to_string(mask.cols) + "x" + std::to_string(mask.rows) +
                       " but the image is " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows));
    }
  }
  const std::vector<cv::Mat> pyramid = BuildOrbPyramid(gray, options);
  const std::vector<cv::Mat> masks = BuildOrbMaskPyramid(mask, options);
  const std::vector<int> budgets = OrbLevelBudgets(options);

  OrbFeatures out;
  std::vector<int> level_begin(pyramid.size() + 1, 0);
  for (size_t level = 0; level < pyramid.size(); ++level) {
    const std::vector<FastCorner> corners =
        DetectOrbLevelCorners(pyramid[level], masks.empty() ? cv::Mat() : masks[level], options);
    std::vector<OrbKeypoint> kps =
        SelectOrbLevelKeypoints(pyramid[level], static_cast<int>(level), corners, budgets[level]);
    OrientOrbKeypoints(pyramid[level], &kps);
    out.keypoints.insert(out.keypoints.end(), kps.begin(), kps.end());
    level_begin[level + 1] = static_cast<int>(out.keypoints.size());
  }
  out.descriptors.create(static_cast<int>(out.keypoints.size()), kOrbDescriptorBytes, CV_8UC1);
  for (size_t level = 0; level < pyramid.size(); ++level) {
    if (level_begin[level] == level_begin[level + 1]) continue;  // nothing to describe: skip the blur
    const cv::Mat blurred = GaussianBlur7(pyramid[level]);
    DescribeOrbKeypoints(blurred, out.keypoints, level_begin[level], level_begin[level + 1], &out.descriptors);
  }
  return out;
}

OrbFeatures DescribeOrbGolden(const cv::Mat& gray, const std::vector<OrbKeypoint>& keypoints,
                              const OrbOptions& options) {
  options.Check();
  CheckGray8(gray, "ORB input");
  OrbFeatures out;
  int max_level = -1;
  for (const OrbKeypoint& kp : keypoints) {
    if (kp.level < 0 || kp.level >= kOrbMaxLevels) {
      throw InputError("ORB keypoint octave " + std::to_string(kp.level) + " is outside 0..7");
    }
    max_level = std::max(max_level, kp.level);
  }
  if (max_level < 0) {
    out.descriptors.create(0, kOrbDescriptorBytes, CV_8UC1);
    return out;
  }
  OrbOptions levels = options;
  levels.nlevels = std::max(options.nlevels, max_level + 1);
  const std::vector<cv::Mat> pyramid = BuildOrbPyramid(gray, levels);
  const int reach = SteeredBriefReach();
  for (const OrbKeypoint& kp : keypoints) {
    const cv::Mat& level = pyramid[kp.level];
    if (kp.x < reach || kp.y < reach || kp.x >= level.cols - reach || kp.y >= level.rows - reach) continue;
    out.keypoints.push_back(kp);
  }
  out.descriptors.create(static_cast<int>(out.keypoints.size()), kOrbDescriptorBytes, CV_8UC1);
  std::vector<cv::Mat> blurred(pyramid.size());
  std::vector<SteeredBriefOffsets> offsets(pyramid.size());
  for (size_t i = 0; i < out.keypoints.size(); ++i) {
    const OrbKeypoint& kp = out.keypoints[i];
    if (blurred[kp.level].empty()) {
      blurred[kp.level] = GaussianBlur7(pyramid[kp.level]);
      offsets[kp.level] = MakeSteeredBriefOffsets(static_cast<int>(blurred[kp.level].step));
    }
    ComputeSteeredBrief(blurred[kp.level], offsets[kp.level], kp.x, kp.y, kp.angle_bin,
                        out.descriptors.ptr<uint8_t>(static_cast<int>(i)));
  }
  return out;
}

}  // namespace covis
