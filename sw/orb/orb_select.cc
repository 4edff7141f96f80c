#include "sw/orb/orb_select.h"

#include <cstring>
#include <string>

#include "sw/core/error.h"
#include "sw/orb/retain_best.h"

namespace covis {

std::vector<FastCorner> SelectOrbCandidates(const std::vector<FastCorner>& corners, const cv::Mat& level_mask,
                                            int budget) {
  if (!level_mask.empty() && level_mask.type() != CV_8UC1) {
    throw InputError("ORB selection: the level mask must be CV_8UC1, got type " + std::to_string(level_mask.type()));
  }
  std::vector<FastCorner> unmasked;
  const std::vector<FastCorner>* in = &corners;
  if (!level_mask.empty()) {
    unmasked.reserve(corners.size());
    for (const FastCorner& c : corners) {
      if (c.x < 0 || c.y < 0 || c.x >= level_mask.cols || c.y >= level_mask.rows) {
        throw InputError("ORB selection: corner (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                         ") lies outside the " + std::to_string(level_mask.cols) + "x" +
                         std::to_string(level_mask.rows) + " level mask");
      }
      if (level_mask.at<uint8_t>(c.y, c.x) != 0) unmasked.push_back(c);
    }
    in = &unmasked;
  }
  std::vector<int64_t> scores(in->size());
  for (size_t i = 0; i < in->size(); ++i) scores[i] = (*in)[i].score;
  std::vector<FastCorner> kept;
  const std::vector<int> best = RetainBest(scores, 2 * budget);
  kept.reserve(best.size());
  for (int i : best) kept.push_back((*in)[i]);  // RetainBest returns ascending indices: raster order stays
  return kept;
}

std::vector<OrbKeypoint> SelectOrbByHarris(int level, const std::vector<FastCorner>& candidates,
                                           const std::vector<int64_t>& harris, int budget) {
  if (harris.size() != candidates.size()) {
    throw InputError("ORB selection: " + std::to_string(harris.size()) + " Harris scores for " +
                     std::to_string(candidates.size()) + " candidates");
  }
  std::vector<OrbKeypoint> keypoints;
  const std::vector<int> best = RetainBest(harris, budget);
  keypoints.reserve(best.size());
  for (int i : best) {
    OrbKeypoint kp;
    kp.level = level;
    kp.x = candidates[i].x;
    kp.y = candidates[i].y;
    kp.fast_score = candidates[i].score;
    kp.harris = harris[i];
    keypoints.push_back(kp);
  }
  return keypoints;
}

OrbFeatures AssembleOrbFeatures(const std::vector<OrbLevelOutput>& levels) {
  size_t total = 0;
  for (size_t k = 0; k < levels.size(); ++k) {
    const OrbLevelOutput& level = levels[k];
    if (level.described.size() != level.keypoints.size()) {
      throw InputError("ORB assembly: level " + std::to_string(k) + " has " + std::to_string(level.keypoints.size()) +
                       " keypoints but " + std::to_string(level.described.size()) + " describe records");
    }
    for (const OrbKeypoint& kp : level.keypoints) {
      if (kp.level != static_cast<int>(k)) {
        throw InputError("ORB assembly: a keypoint of level " + std::to_string(kp.level) + " is in entry " +
                         std::to_string(k));
      }
    }
    total += level.keypoints.size();
  }
  OrbFeatures out;
  out.keypoints.reserve(total);
  out.descriptors.create(static_cast<int>(total), kOrbDescriptorBytes, CV_8UC1);
  for (const OrbLevelOutput& level : levels) {
    for (size_t i = 0; i < level.keypoints.size(); ++i) {
      OrbKeypoint kp = level.keypoints[i];
      const OrbDescribed& r = level.described[i];
      kp.moments = r.moments;
      kp.angle_bin = r.angle_bin;
      std::memcpy(out.descriptors.ptr<uint8_t>(static_cast<int>(out.keypoints.size())), r.descriptor,
                  kOrbDescriptorBytes);
      out.keypoints.push_back(kp);
    }
  }
  return out;
}

}  // namespace covis
