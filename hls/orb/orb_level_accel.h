#pragma once
// orb_level_accel: the streaming pass of one ORB pyramid level, as synthesizable HLS C++. One read of level k at one
// pixel per clock produces
//   (a) the FAST-9 + NMS corners with edge <= x < width - edge, edge <= y < height - edge, as records
//       {score, y, x} in raster order at `corners` (the first corner_capacity of them; corner_count counts all),
//   (b) the 7x7 blur of the level (reflect-101, [18 34 48 56 48 34 18] / 256) at `blur`,
//   (c) when next_width > 0, level k+1 = the INTER_LINEAR_EXACT resize of level k at `next`, from the host's axis
//       tables at `coef` (next_width column words, then next_height row words, {weight1[24:16], index0[15:0]}).
// Bit-exact with DetectOrbLevelCorners (no mask), GaussianBlur7 and ResizeLinearExact (sw/orb); docs/kernels/orb.md
// "Hardware" is the contract, hw/ip/orb/data/orb_level.regs.json the register map. Strides are in bytes (multiples
// of 8). Rows are written as whole 64-bit words (the bytes past the row's end in its last word are zero); corner
// records are written in pairs (an odd count leaves a zero record after the last one), so buffers hold whole words.
//
// status: kOrbLevelStatus* (orb_types.h). bad_size / bad_align end the run before any memory traffic; a coefficient
// table that is out of range or whose emission columns / rows do not strictly increase ends it after the table read.
// cycles: the iteration count of the II=1 loops (table read + pass), the C-sim's stand-in for the RTL's counter.

#include "hls/orb/orb_types.h"

void orb_level_accel(const ap_uint<64>* src, ap_uint<32> src_stride, ap_uint<32> width, ap_uint<32> height,
                     ap_uint<32> threshold, ap_uint<32> edge, ap_uint<64>* corners, ap_uint<32> corner_capacity,
                     ap_uint<64>* blur, ap_uint<32> blur_stride, ap_uint<64>* next, ap_uint<32> next_stride,
                     ap_uint<32> next_width, ap_uint<32> next_height, const ap_uint<64>* coef,
                     ap_uint<32>& corner_count, ap_uint<32>& status, ap_uint<32>& cycles);
