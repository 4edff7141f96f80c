#pragma once
// The 64-bin integer angle quantiser of orb_patch_accel (QuantizeOrbAngle in sw/orb/orientation.h, docs/kernels/orb.md
// section 4): fold (m10, m01) into the first octant, count the in-octant bin boundaries below the angle with
// compare-only products (both < 2^63 for |m| < 2^20), unfold by the swap and the signs. A header of its own so the
// unit test can hold it to the golden quantiser directly, boundary by boundary.

#include "hls/common/hls_compat.h"

// round(tan(2.8125 + 5.625 i deg) * 2^43), the contract's table (orb_angle_test checks it against covis::kOrbTanQ43).
constexpr unsigned long long kOrbKernelTanQ43[8] = {432124340460ull,  1304777144928ull, 2203306602693ull,
                                                    3147292408561ull, 4160242164968ull, 5272175264032ull,
                                                    6523627194980ull, 7972314009107ull};

inline unsigned OrbAngleBin(int m10, int m01) {
#pragma HLS INLINE
  unsigned long long ax = static_cast<unsigned long long>(m10 < 0 ? -m10 : m10);
  unsigned long long ay = static_cast<unsigned long long>(m01 < 0 ? -m01 : m01);
  const bool swapped = ay > ax;
  if (swapped) {
    const unsigned long long s = ax;
    ax = ay;
    ay = s;
  }
  unsigned t = 0;
  for (int i = 0; i < 8; ++i) {
#pragma HLS UNROLL
    t += (ay << 43) > ax * kOrbKernelTanQ43[i] ? 1u : 0u;
  }
  unsigned bin = swapped ? 16 - t : t;
  if (m10 < 0) bin = 32 - bin;
  if (m01 < 0) bin = (64 - bin) & 63u;
  return bin;
}
