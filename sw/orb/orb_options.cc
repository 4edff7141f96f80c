#include "sw/orb/orb_options.h"

#include <cmath>

#include "sw/core/error.h"

namespace covis {

void OrbOptions::Check() const {
  if (nfeatures < 1 || nfeatures > 1000000) {
    throw InputError("ORB nfeatures must be in 1..1000000, got " + std::to_string(nfeatures));
  }
  if (scale_factor != 1.2f) {
    throw InputError("ORB scaleFactor " + std::to_string(scale_factor) +
                     " is not supported: the integer pyramid is specified for 1.2 only");
  }
  if (nlevels < 1 || nlevels > kOrbMaxLevels) {
    throw InputError("ORB nlevels must be in 1..8, got " + std::to_string(nlevels));
  }
  if (edge_threshold < kOrbMinEdgeThreshold || edge_threshold > 1024) {
    throw InputError("ORB edgeThreshold must be in 18..1024 (the descriptor tests reach 18 px), got " +
                     std::to_string(edge_threshold));
  }
  if (first_level != 0) throw InputError("ORB firstLevel must be 0, got " + std::to_string(first_level));
  if (wta_k != 2) throw InputError("ORB WTA_K must be 2, got " + std::to_string(wta_k));
  if (patch_size != 31) throw InputError("ORB patchSize must be 31, got " + std::to_string(patch_size));
  if (fast_threshold < 0 || fast_threshold > 255) {
    throw InputError("ORB fastThreshold must be in 0..255, got " + std::to_string(fast_threshold));
  }
  accel.Check();
}

std::vector<int> OrbLevelBudgets(const OrbOptions& options) {
  const int nlevels = options.nlevels;
  std::vector<int> budgets(nlevels);
  const double scale_factor = options.scale_factor;  // cv::ORB holds it as a double
  const float factor = static_cast<float>(1.0 / scale_factor);
  float ndesired = options.nfeatures * (1 - factor) /
                   (1 - static_cast<float>(std::pow(static_cast<double>(factor), static_cast<double>(nlevels))));
  int sum = 0;
  for (int level = 0; level < nlevels - 1; ++level) {
    budgets[level] = cvRound(ndesired);
    sum += budgets[level];
    ndesired *= factor;
  }
  budgets[nlevels - 1] = std::max(options.nfeatures - sum, 0);
  return budgets;
}

float OrbLevelScale(const OrbOptions& options, int level) {
  return static_cast<float>(std::pow(static_cast<double>(options.scale_factor), static_cast<double>(level)));
}

std::vector<cv::Size> OrbLevelSizes(cv::Size image, const OrbOptions& options) {
  std::vector<cv::Size> sizes;
  for (int level = 0; level < options.nlevels; ++level) {
    const float scale = OrbLevelScale(options, level);
    sizes.emplace_back(cvRound(image.width / scale), cvRound(image.height / scale));
  }
  return sizes;
}

}  // namespace covis
