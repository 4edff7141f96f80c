#pragma once
// Limits, status bits, memory word layouts and the parameter checks of the two ORB kernels (orb_level_accel,
// orb_patch_accel). The register descriptions hw/ip/orb/data/orb_{level,patch}.regs.json and docs/kernels/orb.md
// ("Hardware") are the contract; the C-sim wrappers (sim/orb/orb_csim.cc) and the kernels share this one copy of it.
// C++14 (Vitis HLS): no inline variables.

#include "hls/common/hls_compat.h"
#include "regs/orb_level_consts.h"  // generated from hw/ip/orb/data/orb_level.regs.json
#include "regs/orb_patch_consts.h"  // generated from hw/ip/orb/data/orb_patch.regs.json

#ifndef COVIS_ORB_MAX_WIDTH
#define COVIS_ORB_MAX_WIDTH covis::regs::orb_level::kMaxWidthDefault
#endif
#ifndef COVIS_ORB_MAX_HEIGHT
#define COVIS_ORB_MAX_HEIGHT covis::regs::orb_level::kMaxHeightDefault
#endif

// orb_level_accel: the line buffers and the column table hold MAX_WIDTH, the row table MAX_HEIGHT (regs.json params).
constexpr unsigned kOrbLevelMaxWidth = COVIS_ORB_MAX_WIDTH;
constexpr unsigned kOrbLevelMaxHeight = COVIS_ORB_MAX_HEIGHT;
constexpr unsigned kOrbLevelMinSize = covis::regs::orb_level::kMinSize;  // the FAST ring and the blur's reflect-101
constexpr unsigned kOrbLevelMaxThreshold = covis::regs::orb_level::kMaxThreshold;
constexpr unsigned kOrbMaxEdge = covis::regs::orb_level::kMaxEdge;
static_assert(kOrbLevelMaxWidth >= kOrbLevelMinSize && kOrbLevelMaxWidth <= 4095, "12-bit x field");
static_assert(kOrbLevelMaxHeight >= kOrbLevelMinSize && kOrbLevelMaxHeight <= 4095, "12-bit y field");
constexpr unsigned kOrbLevelMaxWordsPerRow = (kOrbLevelMaxWidth + 7) / 8;

// orb_patch_accel.
constexpr unsigned kOrbPatchMaxSize = covis::regs::orb_patch::kMaxSize;
constexpr unsigned kOrbHarrisRadius = covis::regs::orb_patch::kHarrisRadius;  // 9x9 raw patch
constexpr unsigned kOrbMomentRadius = covis::regs::orb_patch::kMomentRadius;  // 31x31 raw disc
constexpr unsigned kOrbBriefRadius = covis::regs::orb_patch::kBriefRadius;  // 37x37 blurred patch
constexpr unsigned kOrbPatchModeHarris = covis::regs::orb_patch::kModeHarris;
constexpr unsigned kOrbPatchModeDescribe = covis::regs::orb_patch::kModeDescribe;
// Records in 64-bit words: int64 H; m10 | m01, bin + 7 zero bytes, 32 descriptor bytes.
constexpr unsigned kOrbHarrisRecordWords = covis::regs::orb_patch::kHarrisRecordBytes / 8;
constexpr unsigned kOrbDescribeRecordWords = covis::regs::orb_patch::kDescribeRecordBytes / 8;
constexpr unsigned kOrbKernelAngleBins = 64;
constexpr unsigned kOrbKernelTests = 256;

// Status bits (orb_level).
constexpr unsigned kOrbLevelStatusBadSize = covis::regs::orb_level::kStatusBadSize;
constexpr unsigned kOrbLevelStatusOverflow = covis::regs::orb_level::kStatusOverflow;
constexpr unsigned kOrbLevelStatusAxiError = covis::regs::orb_level::kStatusAxiError;
constexpr unsigned kOrbLevelStatusBadAlign = covis::regs::orb_level::kStatusBadAlign;
// Status bits (orb_patch).
constexpr unsigned kOrbPatchStatusBadSize = covis::regs::orb_patch::kStatusBadSize;
constexpr unsigned kOrbPatchStatusBadKeypoint = covis::regs::orb_patch::kStatusBadKeypoint;
constexpr unsigned kOrbPatchStatusAxiError = covis::regs::orb_patch::kStatusAxiError;
constexpr unsigned kOrbPatchStatusBadAlign = covis::regs::orb_patch::kStatusBadAlign;
constexpr unsigned kOrbPatchStatusBadMode = covis::regs::orb_patch::kStatusBadMode;

// Corner / keypoint record {score[31:24], y[23:12], x[11:0]}; two per 64-bit word, the earlier one in bits 31:0.
inline unsigned OrbPackCorner(unsigned x, unsigned y, unsigned score) {
  return ((score & 0xFFu) << 24) | ((y & 0xFFFu) << 12) | (x & 0xFFFu);
}
inline unsigned OrbCornerX(unsigned record) { return record & 0xFFFu; }
inline unsigned OrbCornerY(unsigned record) { return (record >> 12) & 0xFFFu; }

// Resize coefficient word {weight1[24:16], index0[15:0]}, two per 64-bit word (columns first, then rows).
inline unsigned OrbCoefIndex0(unsigned word) { return word & 0xFFFFu; }
inline unsigned OrbCoefWeight1(unsigned word) { return (word >> 16) & 0x1FFu; }

// Parameter checks that end a run before any memory traffic (the C-sim wrappers call them too, to know which
// buffers a run will touch). Strides are in bytes.
inline unsigned OrbLevelParamStatus(unsigned src_stride, unsigned width, unsigned height, unsigned threshold,
                                    unsigned edge, unsigned blur_stride, unsigned next_stride, unsigned next_width,
                                    unsigned next_height) {
  unsigned status = 0;
  if (width < kOrbLevelMinSize || width > kOrbLevelMaxWidth) status |= kOrbLevelStatusBadSize;
  if (height < kOrbLevelMinSize || height > kOrbLevelMaxHeight) status |= kOrbLevelStatusBadSize;
  if (threshold > kOrbLevelMaxThreshold || edge > kOrbMaxEdge) status |= kOrbLevelStatusBadSize;
  if (src_stride < width || blur_stride < width) status |= kOrbLevelStatusBadSize;
  if (next_width != 0 && (next_width > width || next_height < 1 || next_height > height || next_stride < next_width)) {
    status |= kOrbLevelStatusBadSize;
  }
  if ((src_stride & 7u) != 0 || (blur_stride & 7u) != 0 || (next_width != 0 && (next_stride & 7u) != 0)) {
    status |= kOrbLevelStatusBadAlign;
  }
  return status;
}

inline unsigned OrbPatchParamStatus(unsigned mode, unsigned level_stride, unsigned blur_stride, unsigned width,
                                    unsigned height) {
  if (mode != kOrbPatchModeHarris && mode != kOrbPatchModeDescribe) return kOrbPatchStatusBadMode;
  unsigned status = 0;
  const bool describe = mode == kOrbPatchModeDescribe;
  if (width < 1 || width > kOrbPatchMaxSize || height < 1 || height > kOrbPatchMaxSize) status |= kOrbPatchStatusBadSize;
  if (level_stride < width || (describe && blur_stride < width)) status |= kOrbPatchStatusBadSize;
  if ((level_stride & 7u) != 0 || (describe && (blur_stride & 7u) != 0)) status |= kOrbPatchStatusBadAlign;
  return status;
}

// A keypoint whose patch for `mode` leaves the level gets a zero record and sets bad_keypoint.
inline bool OrbPatchKeypointInside(unsigned mode, unsigned x, unsigned y, unsigned width, unsigned height) {
  const unsigned r = mode == kOrbPatchModeHarris ? kOrbHarrisRadius : kOrbBriefRadius;
  return x >= r && y >= r && x + r < width && y + r < height;
}
