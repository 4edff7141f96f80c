#pragma once
// The host-side constants of one frame size that the accelerated path hands to the ORB IPs: per level its size,
// feature budget and the resize taps that produce the next level (orb_level takes them as coefficient words,
// drivers/orb/orb_records.h).
// Computed once per image size (floating point exactly as cv::ORB, like OrbLevelSizes and MakeLinearExactAxis);
// nothing here runs per frame. The mask pyramid for masked calls is BuildOrbMaskPyramid (sw/orb/orb_pyramid.h).

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/orb/orb_options.h"

namespace covis {

// Largest image side the accelerated path takes: the IPs' records hold 12-bit coordinates.
inline constexpr int kOrbMaxLevelSide = 4095;

// One output sample of the resize to the next level, as orb_level computes it: source samples index0 and
// index0 + 1 with Q8 weights 256 - weight1 and weight1 (index0 alone when weight1 is 0, which gives the same sum).
struct OrbResizeTap {
  uint32_t index0 = 0;
  uint32_t weight1 = 0;  // 0..256
  friend bool operator==(const OrbResizeTap&, const OrbResizeTap&) = default;
};

struct OrbLevelPlan {
  int level = 0;
  cv::Size size;          // this level's width x height (OrbLevelSizes)
  float scale = 1.0f;     // OrbLevelScale: keypoint x, y times this are level-0 coordinates
  int budget = 0;         // N_k (OrbLevelBudgets); the ARM keeps the best 2 N_k by FAST score, then N_k by Harris
  bool detects = false;   // false when the level is not wider and taller than 2 * edgeThreshold: no corners there
  cv::Size next_size;     // level k+1's size; (0, 0) for the last level (orb_level's next_width = 0)
  // next_size.width column taps followed by next_size.height row taps of the INTER_LINEAR_EXACT resize of this
  // level to next_size. Empty for the last level.
  std::vector<OrbResizeTap> resize_taps;
};

struct OrbFramePlan {
  cv::Size image;
  OrbOptions options;
  std::vector<OrbLevelPlan> levels;  // options.nlevels entries
  int total_budget = 0;              // sum of the budgets (= nfeatures)
  // Levels 0 .. active_levels-1 detect; every later level is smaller and has no keypoints either, so the
  // accelerator never needs to build, blur or scan it (the last active level runs orb_level with next_width = 0).
  int active_levels = 0;
};

// Throws InputError for invalid options, an image side outside 1..kOrbMaxLevelSide (the 12-bit record fields), or
// an image too small for the levels requested (a level side < 1, as BuildOrbPyramid throws).
OrbFramePlan MakeOrbFramePlan(cv::Size image, const OrbOptions& options);

// The resize one level's taps describe, applied in software exactly as orb_level does (two taps per axis,
// Q8 x Q8, (v + 2^15) >> 16). Equals ResizeLinearExact(src, plan.next_size); tests use it to check the taps
// themselves. Throws InputError when the taps do not fit `src` (index out of range, wrong count).
cv::Mat ResizeWithOrbTaps(const cv::Mat& src, cv::Size next_size, const std::vector<OrbResizeTap>& taps);

}  // namespace covis
