#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/orb/orientation.h"

namespace covis {

extern const int8_t kOrbLearnedPattern[256][4];  // (x1, y1, x2, y2) per test; see rbrief_pattern.cc

inline constexpr int kOrbDescriptorBytes = 32;

// One steered test: the two sample offsets from the keypoint after rotation by a bin angle.
struct SteeredTest {
  int8_t dx1, dy1, dx2, dy2;
};
using SteeredPattern = std::array<SteeredTest, 256>;

// The rotated pattern for every angle bin: offset = (cvRound(x cos t - y sin t), cvRound(x sin t + y cos t)) with
// t = bin * 360 / kOrbAngleBins degrees. A constant table (the ROM of the descriptor engine), built once on the host; rounding is
// half to even like cvRound, and no entry lies within 1e-6 of a rounding tie, so the table does not depend on the
// last bit of the platform's sin/cos (tested).
const std::array<SteeredPattern, kOrbAngleBins>& SteeredBriefTable();

// Largest |dx| or |dy| over the whole table (18: the patch a descriptor reads is 37x37).
int SteeredBriefReach();

// The same table as pixel offsets dy * step + dx for an image with row step `step` (bytes), two per test.
struct SteeredBriefOffsets {
  int step = 0;
  std::vector<int32_t> offsets;  // [bin][test][2]
};
SteeredBriefOffsets MakeSteeredBriefOffsets(int step);

// Descriptor of the keypoint at (x, y) of the blurred level for angle bin `bin`: bit j of byte i is
// I(p1) < I(p2) for test 8i + j. (x, y) must be at least SteeredBriefReach() px inside the level.
void ComputeSteeredBrief(const cv::Mat& blurred, int x, int y, int bin, uint8_t out[kOrbDescriptorBytes]);
// Same, with offsets prepared for blurred.step (must match).
void ComputeSteeredBrief(const cv::Mat& blurred, const SteeredBriefOffsets& offsets, int x, int y, int bin,
                         uint8_t out[kOrbDescriptorBytes]);

}  // namespace covis
