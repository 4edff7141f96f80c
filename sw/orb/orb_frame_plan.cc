#include "sw/orb/orb_frame_plan.h"

#include <string>

#include "sw/core/error.h"
#include "sw/orb/linear_exact_resize.h"

namespace covis {
namespace {

void AppendAxis(int src_size, int dst_size, std::vector<OrbResizeTap>* taps) {
  const LinearExactAxis axis = MakeLinearExactAxis(src_size, dst_size);
  for (int d = 0; d < dst_size; ++d) {
    // A tap drops index1: it is index0 + 1 whenever its weight is non-zero (MakeLinearExactAxis copies the edge
    // sample with weight 0 otherwise). Asserted here so a change there cannot silently break the format.
    if (axis.weight1[d] != 0 && axis.index1[d] != axis.index0[d] + 1) {
      throw std::logic_error("resize axis: index1 != index0 + 1 with a non-zero weight");
    }
    taps->push_back(OrbResizeTap{static_cast<uint32_t>(axis.index0[d]), axis.weight1[d]});
  }
}

std::string SizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

}  // namespace

OrbFramePlan MakeOrbFramePlan(cv::Size image, const OrbOptions& options) {
  options.Check();
  if (image.width < 1 || image.height < 1 || image.width > kOrbMaxLevelSide || image.height > kOrbMaxLevelSide) {
    throw InputError("ORB accelerator: image " + SizeText(image) + " is outside 1x1 .. " +
                     std::to_string(kOrbMaxLevelSide) + "x" + std::to_string(kOrbMaxLevelSide));
  }
  OrbFramePlan plan;
  plan.image = image;
  plan.options = options;
  const std::vector<cv::Size> sizes = OrbLevelSizes(image, options);
  const std::vector<int> budgets = OrbLevelBudgets(options);
  for (int k = 0; k < options.nlevels; ++k) {
    if (sizes[k].width < 1 || sizes[k].height < 1) {
      throw InputError("ORB input " + SizeText(image) + " is too small for " + std::to_string(options.nlevels) +
                       " pyramid levels (level " + std::to_string(k) + " would be " + SizeText(sizes[k]) + ")");
    }
    OrbLevelPlan level;
    level.level = k;
    level.size = sizes[k];
    level.scale = OrbLevelScale(options, k);
    level.budget = budgets[k];
    level.detects = sizes[k].width > 2 * options.edge_threshold && sizes[k].height > 2 * options.edge_threshold;
    if (k + 1 < options.nlevels) {
      level.next_size = sizes[k + 1];
      level.resize_taps.reserve(sizes[k + 1].width + sizes[k + 1].height);
      AppendAxis(sizes[k].width, sizes[k + 1].width, &level.resize_taps);
      AppendAxis(sizes[k].height, sizes[k + 1].height, &level.resize_taps);
    }
    plan.total_budget += level.budget;
    if (level.detects && plan.active_levels == k) plan.active_levels = k + 1;
    plan.levels.push_back(std::move(level));
  }
  return plan;
}

cv::Mat ResizeWithOrbTaps(const cv::Mat& src, cv::Size next_size, const std::vector<OrbResizeTap>& resize_taps) {
  if (src.empty() || src.type() != CV_8UC1) throw InputError("ORB tap resize: input must be CV_8UC1");
  if (next_size.width < 1 || next_size.height < 1 ||
      resize_taps.size() != static_cast<size_t>(next_size.width) + next_size.height) {
    throw InputError("ORB tap resize: " + std::to_string(resize_taps.size()) + " taps do not describe a " +
                     SizeText(next_size) + " output");
  }
  auto taps = [&](size_t i, int src_size, int* i0, int* i1, uint32_t* w1) {
    if (resize_taps[i].index0 >= static_cast<uint32_t>(src_size) || resize_taps[i].weight1 > 256) {
      throw InputError("ORB tap resize: tap " + std::to_string(i) + " reads outside the source");
    }
    *i0 = static_cast<int>(resize_taps[i].index0);
    *w1 = resize_taps[i].weight1;
    *i1 = *w1 != 0 ? *i0 + 1 : *i0;
    if (*i1 >= src_size) throw InputError("ORB tap resize: tap " + std::to_string(i) + " reads outside the source");
  };
  cv::Mat dst(next_size, CV_8UC1);
  std::vector<uint16_t> r0(next_size.width), r1(next_size.width);
  std::vector<int> cx0(next_size.width), cx1(next_size.width);
  std::vector<uint32_t> cw1(next_size.width);
  for (int x = 0; x < next_size.width; ++x) taps(x, src.cols, &cx0[x], &cx1[x], &cw1[x]);
  for (int y = 0; y < next_size.height; ++y) {
    int y0, y1;
    uint32_t wy;
    taps(next_size.width + y, src.rows, &y0, &y1, &wy);
    const uint8_t* s0 = src.ptr<uint8_t>(y0);
    const uint8_t* s1 = src.ptr<uint8_t>(y1);
    uint8_t* d = dst.ptr<uint8_t>(y);
    for (int x = 0; x < next_size.width; ++x) {
      const uint32_t h0 = s0[cx0[x]] * (256 - cw1[x]) + s0[cx1[x]] * cw1[x];
      const uint32_t h1 = s1[cx0[x]] * (256 - cw1[x]) + s1[cx1[x]] * cw1[x];
      const uint32_t v = h0 * (256 - wy) + h1 * wy;
      d[x] = static_cast<uint8_t>((v + (1u << 15)) >> 16);
    }
  }
  return dst;
}

}  // namespace covis
