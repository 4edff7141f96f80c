#include "sw/orb/orb_pyramid.h"

#include <string>

#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/orb/linear_exact_resize.h"

namespace covis {

std::vector<cv::Mat> BuildOrbPyramid(const cv::Mat& gray, const OrbOptions& options) {
  CheckGray8(gray, "ORB input");
  options.Check();
  const auto sizes = OrbLevelSizes(gray.size(), options);
  std::vector<cv::Mat> levels;
  levels.reserve(sizes.size());
  levels.push_back(gray);
  for (size_t k = 1; k < sizes.size(); ++k) {
    if (sizes[k].width < 1 || sizes[k].height < 1) {
      throw InputError("ORB input " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                       " is too small for " + std::to_string(options.nlevels) + " pyramid levels");
    }
    levels.push_back(ResizeLinearExact(levels.back(), sizes[k]));
  }
  return levels;
}

std::vector<cv::Mat> BuildOrbMaskPyramid(const cv::Mat& mask, const OrbOptions& options) {
  std::vector<cv::Mat> levels;
  if (mask.empty()) return levels;
  CheckGray8(mask, "ORB mask");
  const auto sizes = OrbLevelSizes(mask.size(), options);
  levels.push_back(mask);
  for (size_t k = 1; k < sizes.size(); ++k) {
    cv::Mat level = ResizeLinearExact(levels.back(), sizes[k]);
    level.setTo(0, level < 255);
    levels.push_back(level);
  }
  return levels;
}

}  // namespace covis
