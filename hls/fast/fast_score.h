#pragma once
// The FAST-9 score of a 7x7 window centre and the strict 3x3 maximum test of the FAST + NMS stage (fast_stage.h,
// which fast_accel and orb_level_accel in hls/orb run). Bit-exact with covis::DetectFast9.

#include "hls/fast/fast_window.h"

namespace fast_kernel {

using Pixel = ap_uint<8>;
using Score = ap_uint<8>;
using Diff = ap_int<10>;  // ring - centre, -255..255

constexpr int kRingDx[16] = {0, 1, 2, 3, 3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1};
constexpr int kRingDy[16] = {3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1, 0, 1, 2, 3};

inline Diff Min(Diff a, Diff b) { return a < b ? a : b; }
inline Diff Max(Diff a, Diff b) { return a > b ? a : b; }

// max over the 16 circular arcs of 9 ring entries of the arc's minimum. The minima are built as a doubling
// tree (2, 4, 8, then 9) so the logic depth is 4 comparators + a 16-input max instead of 8 chained ones.
inline Diff MaxArcMin(const Diff d[16]) {
#pragma HLS INLINE
  Diff m2[16], m4[16], m8[16];
#pragma HLS ARRAY_PARTITION variable = m2 complete
#pragma HLS ARRAY_PARTITION variable = m4 complete
#pragma HLS ARRAY_PARTITION variable = m8 complete
  for (int k = 0; k < 16; ++k) {
#pragma HLS UNROLL
    m2[k] = Min(d[k], d[(k + 1) & 15]);
  }
  for (int k = 0; k < 16; ++k) {
#pragma HLS UNROLL
    m4[k] = Min(m2[k], m2[(k + 2) & 15]);
  }
  for (int k = 0; k < 16; ++k) {
#pragma HLS UNROLL
    m8[k] = Min(m4[k], m4[(k + 4) & 15]);
  }
  Diff best = Min(m8[0], d[8]);
  for (int k = 1; k < 16; ++k) {
#pragma HLS UNROLL
    best = Max(best, Min(m8[k], d[(k + 8) & 15]));
  }
  return best;
}

// FAST-9 score of the window centre: the largest threshold at which it is still a corner, or 0 if it is not a
// corner at `threshold` (NMS treats non-corners as score 0, exactly like cv::FAST).
inline Score CentreScore(const Window<Pixel, 7>& win, ap_uint<8> threshold) {
#pragma HLS INLINE
  const int v = win.px[3][3].to_int();
  Diff brighter[16], darker[16];
#pragma HLS ARRAY_PARTITION variable = brighter complete
#pragma HLS ARRAY_PARTITION variable = darker complete
  for (int k = 0; k < 16; ++k) {
#pragma HLS UNROLL
    const int p = win.px[3 + kRingDy[k]][3 + kRingDx[k]].to_int();
    brighter[k] = p - v;
    darker[k] = v - p;
  }
  const Diff strongest = Max(MaxArcMin(brighter), MaxArcMin(darker));
  if (strongest <= Diff(threshold.to_int())) return 0;
  return Score(strongest.to_int() - 1);
}

// Strict 3x3 maximum of the centre of the score window.
inline bool IsStrictMax(const Window<Score, 3>& sw) {
#pragma HLS INLINE
  const unsigned c = sw.px[1][1].to_uint();
  bool keep = c != 0;
  for (int r = 0; r < 3; ++r) {
#pragma HLS UNROLL
    for (int k = 0; k < 3; ++k) {
#pragma HLS UNROLL
      if ((r != 1 || k != 1) && sw.px[r][k].to_uint() >= c) keep = false;
    }
  }
  return keep;
}

}  // namespace fast_kernel
