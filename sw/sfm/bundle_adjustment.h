#pragma once

#include <vector>

#include "sw/sfm/camera.h"
#include "sw/sfm/map.h"

namespace covis::sfm {

struct BundleAdjustmentOptions {
  int max_iterations = 10;
  double huber_px = 2.45;      // sqrt(chi2_0.95, 2 dof) at one-pixel noise
  double outlier_px = 3.0;     // observations beyond this (scaled by the pyramid level) leave the map after BA
  int threads = 1;
  // At least this many poses are held fixed: keyframes outside the window that observe its points, topped up with
  // the oldest window keyframes (never all of them). 2 fixes the scale gauge as well as the rigid one.
  int min_fixed_poses = 2;
  void Check() const;
};

struct BundleAdjustmentReport {
  int poses = 0, fixed_poses = 0, points = 0, observations = 0, removed_observations = 0;
  double initial_rms_px = 0, final_rms_px = 0;
  int iterations = 0;
};

// Local bundle adjustment over the keyframes `window` (optimised) and every point they observe; other keyframes
// that observe those points enter as fixed poses, which fixes gauge and scale. While fewer than
// options.min_fixed_poses exist, the oldest keyframes of the window are held fixed too. Reprojection error in pixels with a Huber loss, points behind a camera are dropped.
BundleAdjustmentReport LocalBundleAdjust(Map* map, const std::vector<int>& window, const Camera& camera,
                                         const BundleAdjustmentOptions& options, float scale_factor);

}  // namespace covis::sfm
