#include "sw/orb/orientation.h"

#include <cmath>
#include <cstdlib>
#include <utility>

namespace covis {

// tan of the in-octant bin boundaries 2.8125 + 5.625 i degrees in Q43. tests/unit/orb/orientation_test.cc checks the
// quantiser against long-double atan2 exhaustively at every boundary for |m10| up to the moment bound.
const uint64_t kOrbTanQ43[kOrbAngleBins / 8] = {
    432124340460ull,   // tan(2.8125 deg)  = 0.049126849769467254...
    1304777144928ull,  // tan(8.4375 deg)  = 0.14833598753834743...
    2203306602693ull,  // tan(14.0625 deg) = 0.25048696019130546...
    3147292408561ull,  // tan(19.6875 deg) = 0.3578057213145241...
    4160242164968ull,  // tan(25.3125 deg) = 0.47296477589131993...
    5272175264032ull,  // tan(30.9375 deg) = 0.59937693368192377...
    6523627194980ull,  // tan(36.5625 deg) = 0.74165054627203537...
    7972314009107ull,  // tan(42.1875 deg) = 0.90634716901914716...
};

OrbMoments IntensityMoments(const cv::Mat& level, int x, int y) {
  const uint8_t* center = level.ptr<uint8_t>(y) + x;
  const int step = static_cast<int>(level.step1());
  int32_t m10 = 0, m01 = 0;
  for (int u = -15; u <= 15; ++u) m10 += u * center[u];
  for (int v = 1; v <= 15; ++v) {
    int32_t v_sum = 0;
    const int d = kOrbUmax[v];
    for (int u = -d; u <= d; ++u) {
      const int plus = center[u + v * step];
      const int minus = center[u - v * step];
      v_sum += plus - minus;
      m10 += u * (plus + minus);
    }
    m01 += v * v_sum;
  }
  return {m10, m01};
}

int QuantizeOrbAngle(int32_t m10, int32_t m01) {
  uint64_t ax = static_cast<uint64_t>(std::llabs(m10));
  uint64_t ay = static_cast<uint64_t>(std::llabs(m01));
  const bool swapped = ay > ax;
  if (swapped) std::swap(ax, ay);
  constexpr int kQuadrant = kOrbAngleBins / 4;
  int t = 0;
  for (int i = 0; i < kOrbAngleBins / 8; ++i) t += (ay << kOrbTanShift) > ax * kOrbTanQ43[i] ? 1 : 0;
  int bin = swapped ? kQuadrant - t : t;  // 0..kQuadrant over the first quadrant
  if (m10 < 0) bin = 2 * kQuadrant - bin;
  if (m01 < 0) bin = (kOrbAngleBins - bin) & (kOrbAngleBins - 1);
  return bin;
}

int OrbAngleBinFromDegrees(float degrees) {
  if (!std::isfinite(degrees)) return 0;
  const double bins = std::nearbyint(static_cast<double>(degrees) / (360.0 / kOrbAngleBins));
  const long b = static_cast<long>(std::fmod(bins, kOrbAngleBins));
  return static_cast<int>((b + kOrbAngleBins) % kOrbAngleBins);
}

}  // namespace covis
