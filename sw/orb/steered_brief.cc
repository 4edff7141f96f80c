#include "sw/orb/steered_brief.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "sw/core/error.h"

namespace covis {
namespace {

std::array<SteeredPattern, kOrbAngleBins> BuildTable() {
  std::array<SteeredPattern, kOrbAngleBins> table{};
  for (int bin = 0; bin < kOrbAngleBins; ++bin) {
    // Quarter turns are exact; everything else goes through double sin/cos (ties are checked to be far away).
    const double t = bin * (2.0 * M_PI / kOrbAngleBins);
    double c = std::cos(t), s = std::sin(t);
    if (bin % (kOrbAngleBins / 4) == 0) {
      const int q = bin / (kOrbAngleBins / 4);
      c = (q == 0) ? 1 : (q == 2) ? -1 : 0;
      s = (q == 1) ? 1 : (q == 3) ? -1 : 0;
    }
    for (int i = 0; i < 256; ++i) {
      const int x1 = kOrbLearnedPattern[i][0], y1 = kOrbLearnedPattern[i][1];
      const int x2 = kOrbLearnedPattern[i][2], y2 = kOrbLearnedPattern[i][3];
      SteeredTest& test = table[bin][i];
      test.dx1 = static_cast<int8_t>(std::nearbyint(x1 * c - y1 * s));
      test.dy1 = static_cast<int8_t>(std::nearbyint(x1 * s + y1 * c));
      test.dx2 = static_cast<int8_t>(std::nearbyint(x2 * c - y2 * s));
      test.dy2 = static_cast<int8_t>(std::nearbyint(x2 * s + y2 * c));
    }
  }
  return table;
}

}  // namespace

const std::array<SteeredPattern, kOrbAngleBins>& SteeredBriefTable() {
  static const std::array<SteeredPattern, kOrbAngleBins> table = BuildTable();
  return table;
}

int SteeredBriefReach() {
  static const int reach = [] {
    int r = 0;
    for (const auto& pattern : SteeredBriefTable())
      for (const auto& t : pattern)
        r = std::max({r, std::abs(t.dx1), std::abs(t.dy1), std::abs(t.dx2), std::abs(t.dy2)});
    return r;
  }();
  return reach;
}

SteeredBriefOffsets MakeSteeredBriefOffsets(int step) {
  SteeredBriefOffsets out;
  out.step = step;
  out.offsets.resize(static_cast<size_t>(kOrbAngleBins) * 512);
  const auto& table = SteeredBriefTable();
  for (int bin = 0; bin < kOrbAngleBins; ++bin) {
    for (int i = 0; i < 256; ++i) {
      const SteeredTest& t = table[bin][i];
      out.offsets[(bin * 256 + i) * 2] = t.dy1 * step + t.dx1;
      out.offsets[(bin * 256 + i) * 2 + 1] = t.dy2 * step + t.dx2;
    }
  }
  return out;
}

void ComputeSteeredBrief(const cv::Mat& blurred, const SteeredBriefOffsets& offsets, int x, int y, int bin,
                         uint8_t out[kOrbDescriptorBytes]) {
  if (offsets.step != static_cast<int>(blurred.step)) throw InputError("steered BRIEF: offsets built for another row step");
  const uint8_t* center = blurred.ptr<uint8_t>(y) + x;
  const int32_t* ofs = offsets.offsets.data() + static_cast<size_t>(bin & (kOrbAngleBins - 1)) * 512;
  for (int i = 0; i < kOrbDescriptorBytes; ++i, ofs += 16) {
    uint32_t byte = 0;
    for (int j = 0; j < 8; ++j) byte |= static_cast<uint32_t>(center[ofs[2 * j]] < center[ofs[2 * j + 1]]) << j;
    out[i] = static_cast<uint8_t>(byte);
  }
}

void ComputeSteeredBrief(const cv::Mat& blurred, int x, int y, int bin, uint8_t out[kOrbDescriptorBytes]) {
  ComputeSteeredBrief(blurred, MakeSteeredBriefOffsets(static_cast<int>(blurred.step)), x, y, bin, out);
}

}  // namespace covis
