#pragma once
// The FAST-9/16 + 3x3 NMS stage of a linear-raster pass, one raster step per call: the stage fast_accel and
// orb_level_accel (hls/orb) both run, so their corners are the same by construction. Its RTL twin is
// hw/ip/fast/rtl/fast_stage.sv.
//
// The caller steps (x, y) over a w x h frame in raster order at one step per loop iteration t (t = y*w + x) and
// keeps stepping with pixel 0 through the flush; the line wrap is ignored, so "one line up" is always "w steps
// earlier" and x alone addresses both line buffers. At the step that takes pixel (x, y):
//   - col receives the 7-pixel column entering the 7x7 window (rows y-6 .. y, col[6] = the pixel), for callers
//     that filter the same window;
//   - the window centre (x-3, y-3) is scored when x >= 6 and 6 <= y < h: the scanned region [3, w-4] x [3, h-4],
//     which also zeroes the windows that straddle a line wrap or hold an earlier frame's lines;
//   - the returned decision is the one for the NMS centre at raster position t - 4w - 4, valid from t = 4w + 4.
// The last centre, (w-4, h-4), is decided at t = (h + 1) w. Stale line-buffer contents never reach a kept
// decision: a decided centre's neighbours were all scored in this frame. For w < 7 or h < 7 nothing is kept.

#include "hls/fast/fast_score.h"
#include "hls/fast/fast_window.h"

namespace fast_kernel {

// The NMS decision of one step: centre (x, y) is a corner with this score when kept.
struct StageDecision {
  bool kept;
  unsigned x;
  unsigned y;
  Score score;
};

// MAX_WIDTH: the widest line the two line buffers hold.
template <int MAX_WIDTH>
class FastStage {
 public:
  FastStage(unsigned width, unsigned height, ap_uint<8> threshold)
      : width_(width), height_(height), threshold_(threshold), nms_start_(4 * width + 4) {}

  StageDecision Step(unsigned t, unsigned x, unsigned y, Pixel pixel, Pixel col[7]) {
#pragma HLS INLINE
    pixel_lines_.ShiftColumn(x, pixel, col);
    window_.ShiftIn(col);
    const bool scored = x >= 6 && y >= 6 && y < height_;
    const Score score = scored ? CentreScore(window_, threshold_) : Score(0);

    Score score_col[3];
#pragma HLS ARRAY_PARTITION variable = score_col complete
    score_lines_.ShiftColumn(x, score, score_col);
    score_window_.ShiftIn(score_col);

    // The NMS centre t - 4w - 4 is (x - 4, y - 4), one line up when that wraps.
    StageDecision decision;
    decision.kept = t >= nms_start_ && IsStrictMax(score_window_);
    decision.x = x >= 4 ? x - 4 : x + width_ - 4;
    decision.y = x >= 4 ? y - 4 : y - 5;
    decision.score = score_window_.px[1][1];
    return decision;
  }

 private:
  const unsigned width_;
  const unsigned height_;
  const ap_uint<8> threshold_;
  const unsigned nms_start_;  // first step whose NMS centre is a pixel of this frame
  // Storage shapes and their pragmas (partitioning, BRAM binding): fast_window.h.
  LineBuffer<Pixel, 6, MAX_WIDTH> pixel_lines_;  // 6 x MAX_WIDTH x 8 bit
  LineBuffer<Score, 2, MAX_WIDTH> score_lines_;  // 2 x MAX_WIDTH x 8 bit
  Window<Pixel, 7> window_;
  Window<Score, 3> score_window_;
};

}  // namespace fast_kernel
