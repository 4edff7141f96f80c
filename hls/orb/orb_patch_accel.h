#pragma once
// orb_patch_accel: the per-keypoint engine of the ORB accelerator, as synthesizable HLS C++. For kp_count keypoint
// records {score, y, x} at `kp` (score ignored) it writes one record per keypoint, in list order, at `out`:
//   mode 0 (Harris):   the 9x9 raw patch from `level` -> int64 H = 25(ab - c^2) - (a + b)^2 (HarrisScore);
//   mode 1 (describe): the 31x31 raw disc -> int32 m10, int32 m01 (IntensityMoments), the 64-bin angle
//                      (QuantizeOrbAngle), and the 37x37 blurred patch from `blur` -> 256 steered tests through the
//                      rotated-test ROM (ComputeSteeredBrief): 48 bytes = m10 | m01, bin + 7 zero bytes, descriptor.
// docs/kernels/orb.md "Hardware" is the contract, hw/ip/orb/data/orb_patch.regs.json the register map. A keypoint
// whose patch leaves the level (mode 0: 4 <= x < w-4, mode 1: 18 <= x < w-18, y likewise) gets an all-zero record and
// sets bad_keypoint; bad_size / bad_align / bad_mode end the run before any memory traffic.
// cycles: per keypoint the longer of its patch fetch (words) and its compute loop, summed: the C-sim's stand-in for
// the RTL's counter (fetch and compute of consecutive keypoints overlap in the dataflow).

#include "hls/orb/orb_types.h"

void orb_patch_accel(ap_uint<32> mode, const ap_uint<64>* level, ap_uint<32> level_stride, const ap_uint<64>* blur,
                     ap_uint<32> blur_stride, ap_uint<32> width, ap_uint<32> height, const ap_uint<64>* kp,
                     ap_uint<32> kp_count, ap_uint<64>* out, ap_uint<32>& status, ap_uint<32>& cycles);
