#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace covis {

// Intensity-centroid moments over cv::ORB's circular 31x31 patch (umax table for radius 15), integer:
// m10 = sum u I(x+u, y+v), m01 = sum v I(x+u, y+v). |m10|, |m01| <= 255 * 2448 < 2^20.
struct OrbMoments {
  int32_t m10 = 0;
  int32_t m01 = 0;
};
inline constexpr int kOrbUmax[16] = {15, 15, 15, 15, 14, 14, 14, 13, 13, 12, 11, 10, 9, 8, 6, 3};
inline constexpr int32_t kOrbMomentBound = 255 * 2448;

// (x, y) must be >= 15 px inside the level.
OrbMoments IntensityMoments(const cv::Mat& level, int x, int y);

// The angle quantiser: 64 bins of 5.625 degrees, bin k centred on k * 5.625 degrees of atan2(m01, m10), with no
// arithmetic beyond integer compare and multiply. Fold (|m10|, |m01|) into the first octant (swap when |m01| > |m10|),
// count how many of the 8 in-octant bin boundaries 2.8125 + 5.625 i degrees lie below the angle by comparing
// |m01'| * 2^43 > |m10'| * kOrbTanQ43[i] (operands < 2^63), then unfold by the swap and the signs.
// (0, 0) -> bin 0 (fastAtan2(0, 0) = 0). 64 rather than 32 bins: measured, see docs/kernels/orb.md.
inline constexpr int kOrbAngleBins = 64;
inline constexpr int kOrbTanShift = 43;
extern const uint64_t kOrbTanQ43[kOrbAngleBins / 8];  // round(tan(2.8125 + 5.625 i deg) * 2^43)

int QuantizeOrbAngle(int32_t m10, int32_t m01);

// Bin centre in degrees for cv::KeyPoint::angle (API boundary).
inline float OrbAngleBinDegrees(int bin) { return static_cast<float>(bin) * (360.0f / kOrbAngleBins); }

// The bin of a float angle in degrees (nearest centre), for keypoints handed to compute() by a caller.
int OrbAngleBinFromDegrees(float degrees);

}  // namespace covis
