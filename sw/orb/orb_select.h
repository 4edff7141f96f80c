#pragma once
// The ARM-side steps of the accelerated ORB path (docs/kernels/orb.md, "Frame schedule"): from the corner records
// orb_level wrote for a level, choose the candidates for orb_patch's Harris pass; from their Harris scores choose
// the keypoints for its describe pass; assemble the per-level results into the OrbFeatures ExtractOrbGolden returns.
// Composed, these equal SelectOrbLevelKeypoints + OrientOrbKeypoints + DescribeOrbKeypoints (orb_select_test).

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/fast/fast9.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/steered_brief.h"

namespace covis {

// Step 5a. `corners` are one level's corners in raster order, already edge-filtered (as orb_level writes them).
// Drops corners where `level_mask` (empty, or CV_8UC1 of the level's size: BuildOrbMaskPyramid) is 0, then keeps
// RetainBest(FAST score, 2 * budget). Result in raster order. Throws InputError for a mask of the wrong type or a
// corner outside it.
std::vector<FastCorner> SelectOrbCandidates(const std::vector<FastCorner>& corners, const cv::Mat& level_mask,
                                            int budget);

// Step 5b. `harris[i]` is HarrisScore of candidates[i] (orb_patch mode 0). Keeps RetainBest(harris, budget) in raster
// order, as OrbKeypoints with level, x, y, fast_score and harris set (moments and angle_bin zero).
// Throws InputError when the sizes differ.
std::vector<OrbKeypoint> SelectOrbByHarris(int level, const std::vector<FastCorner>& candidates,
                                           const std::vector<int64_t>& harris, int budget);

// What the describe pass (orb_patch mode 1) measured for one keypoint.
struct OrbDescribed {
  OrbMoments moments;
  int32_t angle_bin = 0;
  uint8_t descriptor[kOrbDescriptorBytes] = {};
};

// One level's result: the keypoints of step 5b and, per keypoint, what its describe pass measured.
struct OrbLevelOutput {
  std::vector<OrbKeypoint> keypoints;
  std::vector<OrbDescribed> described;
};

// Levels in ascending order (entry k is level k): keypoints concatenated, moments and angle bin taken from the
// described entries, descriptor row i from entry i. Throws InputError when a level's record count differs from its keypoint
// count or a keypoint's level is not its entry's index.
OrbFeatures AssembleOrbFeatures(const std::vector<OrbLevelOutput>& levels);

}  // namespace covis
