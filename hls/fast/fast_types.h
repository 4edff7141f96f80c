#pragma once
// Compile-time limits, stream beat types, record packing and status bits of the FAST kernel (fast_accel.cc). The
// host's side of the same stream formats (unpacking, the record-stream decoder, frame packing) is the codec
// drivers/fast/fast_records.h; the tests hold FastPackCorner and the codec to each other.

#include "hls/common/hls_compat.h"
#include "regs/fast_consts.h"  // generated from hw/ip/fast/data/fast.regs.json

#ifndef COVIS_FAST_MAX_WIDTH
#define COVIS_FAST_MAX_WIDTH covis::regs::fast::kMaxWidthDefault
#endif

// Widest line the line buffers hold; a -DCOVIS_FAST_MAX_WIDTH=1024 build halves the line-buffer memory.
constexpr unsigned kFastMaxWidth = COVIS_FAST_MAX_WIDTH;
// Coordinates travel in 12-bit fields, and 4095 is reserved for the terminator record.
constexpr unsigned kFastMaxHeight = covis::regs::fast::kMaxHeight;
constexpr unsigned kFastMaxThreshold = covis::regs::fast::kMaxThreshold;
static_assert(kFastMaxWidth >= 7 && kFastMaxWidth <= 4095, "FAST max width must fit the 12-bit x field");

// Input: one 8-bit grey pixel per beat, raster order. TUSER = 1 on the first pixel of the frame only,
// TLAST = 1 on the last pixel of every line.
using FastPixelBeat = ap_axiu<8, 1, 0, 0>;

// Output: one corner per beat, record layout x[11:0], y[23:12], score[31:24], in raster order; the stream ends
// with exactly one terminator record carrying TLAST = 1 (so an AXI DMA S2MM transfer completes even without
// corners). Kept corners always have score >= 1 (a score-0 corner can never be a strict 3x3 maximum), so the
// terminator (score 0) is unambiguous.
using FastCornerBeat = ap_axiu<32, 1, 0, 0>;

constexpr unsigned kFastTerminatorRecord = covis::regs::fast::kTerminatorRecord;  // x = y = 4095, score 0

// Bits of the status output.
constexpr unsigned kFastStatusBadWidth = covis::regs::fast::kStatusBadWidth;  // width == 0 or width > kFastMaxWidth
constexpr unsigned kFastStatusBadHeight = covis::regs::fast::kStatusBadHeight;  // height == 0 or height > kFastMaxHeight
constexpr unsigned kFastStatusBadThreshold = covis::regs::fast::kStatusBadThreshold;  // threshold > kFastMaxThreshold
constexpr unsigned kFastStatusFraming = covis::regs::fast::kStatusFraming;  // TUSER/TLAST not where the raster says; frame still consumed

constexpr unsigned kFastStatusParamMask = kFastStatusBadWidth | kFastStatusBadHeight | kFastStatusBadThreshold;

// Plain integer arithmetic (not range assignment) so that the shim and the vendor ap_uint agree.
inline ap_uint<32> FastPackCorner(unsigned x, unsigned y, unsigned score) {
  return ap_uint<32>(((score & 0xFFu) << 24) | ((y & 0xFFFu) << 12) | (x & 0xFFFu));
}
