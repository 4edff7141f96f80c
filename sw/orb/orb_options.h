#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/accel/accel_options.h"

namespace covis {

// The parameters of cv::ORB that the integer model supports exactly. The fixed ones (scale factor 1.2f, first level
// 0, WTA_K 2, Harris score, patch size 31) are fields so that a caller porting cv::ORB code gets a clear error
// rather than a silently different detector.
struct OrbOptions {
  int nfeatures = 500;
  float scale_factor = 1.2f;  // only 1.2f: the pyramid weights and level sizes are specified for it
  int nlevels = 8;            // 1..8
  int edge_threshold = 31;    // >= kOrbMinEdgeThreshold: the steered tests read 18 px around the keypoint
  int first_level = 0;        // only 0
  int wta_k = 2;              // only 2
  int patch_size = 31;        // only 31 (the learned pattern and the orientation disc are for 31x31)
  int fast_threshold = 20;    // 0..255
  // Where the extraction runs (sw/accel/accel_options.h): auto = the ORB IPs of the board when present, sim = their
  // twin, off = the integer golden model. The result is the same on every backend.
  accel::AccelOptions accel;

  // Throws InputError naming the first field that is out of range or unsupported (the accelerator's too).
  void Check() const;
};

// Smallest edge threshold: the steered BRIEF tests reach 18 px from the keypoint (checked against the rotated table).
inline constexpr int kOrbMinEdgeThreshold = 18;
inline constexpr int kOrbMaxLevels = 8;

// cv::ORB's per-level feature budgets: ndesired = n(1-f)/(1-f^nlevels), f = 1/scaleFactor, rounded per level, the
// last level takes the rest. Host-side parameter arithmetic (float, exactly as cv::ORB), not part of the kernel.
std::vector<int> OrbLevelBudgets(const OrbOptions& options);

// cv::ORB's level scale (float)pow(scaleFactor, level) and level size (cvRound(cols/scale), cvRound(rows/scale)).
float OrbLevelScale(const OrbOptions& options, int level);
std::vector<cv::Size> OrbLevelSizes(cv::Size image, const OrbOptions& options);

}  // namespace covis
