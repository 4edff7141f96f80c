#include "hls/fast/fast_accel.h"

#include "hls/fast/fast_score.h"
#include "hls/fast/fast_window.h"

// Theory of operation (docs/kernels/fast.md has the full story).
//
// The kernel is one II=1 loop over the raster plus a flush of width + 1 cycles. It is a linear-raster delay
// design: every structure advances by exactly one pixel per cycle, with line wrap ignored, so that "one line
// earlier" is always "width cycles earlier" and a single column counter addresses every line buffer.
//
//   cycle t, pixel (x, y) of the raster     -> 7x7 window whose bottom-right pixel is (x, y)
//   FAST score of centre (x-3, y-3)          (forced to 0 unless 3 <= x-3 and 3 <= y-3 <= height-4: this also
//                                             zeroes the windows that straddle a line wrap)
//   3x3 score window whose centre is the score produced width + 1 cycles earlier, i.e. image centre t - 4w - 4
//
// The last possible corner, (w-4, h-4), is decided at cycle (h+1)*w, hence the flush. Stale line-buffer
// contents from an earlier frame never reach an output: windows touching them belong to centres with y < 6
// (score forced to 0), and a valid NMS centre's neighbours were all scored in this frame.
//
// For width < 7 or height < 7 no centre is valid, so nothing is emitted; the kernel still consumes the frame.

namespace {

using fast_kernel::CentreScore;
using fast_kernel::IsStrictMax;
using fast_kernel::Pixel;
using fast_kernel::Score;

void WriteRecord(hls::stream<FastCornerBeat>& out, ap_uint<32> data, bool last) {
#pragma HLS INLINE
  FastCornerBeat beat;
  beat.data = data;
  beat.user = 0;
  beat.last = last ? 1 : 0;
  out.write(beat);
}

}  // namespace

void fast_accel(hls::stream<FastPixelBeat>& src, hls::stream<FastCornerBeat>& corners, ap_uint<32> width,
                ap_uint<32> height, ap_uint<32> threshold, ap_uint<32>& corner_count, ap_uint<32>& status) {
#pragma HLS INTERFACE mode = axis port = src
#pragma HLS INTERFACE mode = axis port = corners
#pragma HLS INTERFACE mode = s_axilite port = width bundle = control
#pragma HLS INTERFACE mode = s_axilite port = height bundle = control
#pragma HLS INTERFACE mode = s_axilite port = threshold bundle = control
#pragma HLS INTERFACE mode = s_axilite port = corner_count bundle = control
#pragma HLS INTERFACE mode = s_axilite port = status bundle = control
#pragma HLS INTERFACE mode = s_axilite port = return bundle = control

  unsigned param_status = 0;
  if (width == 0 || width > kFastMaxWidth) param_status |= kFastStatusBadWidth;
  if (height == 0 || height > kFastMaxHeight) param_status |= kFastStatusBadHeight;
  if (threshold > kFastMaxThreshold) param_status |= kFastStatusBadThreshold;
  if (param_status != 0) {
    WriteRecord(corners, kFastTerminatorRecord, true);
    corner_count = 0;
    status = param_status;
    return;
  }

  const unsigned w = width.to_uint();
  const unsigned h = height.to_uint();
  const ap_uint<8> t8 = threshold.to_uint();
  const unsigned pixels = w * h;
  const unsigned total = pixels + w + 1;  // raster + flush up to the decision for the last centre
  const unsigned nms_start = 4 * w + 4;   // first cycle whose NMS centre is a pixel of this frame

  // Storage shapes and their pragmas (partitioning, BRAM binding): see fast_window.h.
  LineBuffer<Pixel, 6, kFastMaxWidth> pixel_lines;  // 6 x kFastMaxWidth x 8 bit
  LineBuffer<Score, 2, kFastMaxWidth> score_lines;  // 2 x kFastMaxWidth x 8 bit
  Window<Pixel, 7> win;
  Window<Score, 3> score_win;

  unsigned x = 0;  // raster position of the pixel entering this cycle (keeps counting through the flush)
  unsigned y = 0;
  unsigned count = 0;
  bool framing_error = false;

  for (unsigned t = 0; t < total; ++t) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 50 max = 8392705 avg = 307841
    Pixel pixel = 0;
    if (t < pixels) {
      const FastPixelBeat beat = src.read();
      pixel = beat.data;
      const bool want_user = t == 0;
      const bool want_last = x == w - 1;
      if ((beat.user != 0) != want_user || (beat.last != 0) != want_last) framing_error = true;
    }

    Pixel col[7];
#pragma HLS ARRAY_PARTITION variable = col complete
    pixel_lines.ShiftColumn(x, pixel, col);
    win.ShiftIn(col);

    // Centre (x-3, y-3) lies in the scanned region [3, w-4] x [3, h-4] exactly when x >= 6, y >= 6, y < h.
    const bool scored = x >= 6 && y >= 6 && y < h;
    const Score score = scored ? CentreScore(win, t8) : Score(0);

    Score score_col[3];
#pragma HLS ARRAY_PARTITION variable = score_col complete
    score_lines.ShiftColumn(x, score, score_col);
    score_win.ShiftIn(score_col);

    if (t >= nms_start && IsStrictMax(score_win)) {
      // NMS centre = raster position t - 4w - 4 = (x - 4, y - 4), one line up when that wraps.
      const unsigned cx = x >= 4 ? x - 4 : x + w - 4;
      const unsigned cy = x >= 4 ? y - 4 : y - 5;
      WriteRecord(corners, FastPackCorner(cx, cy, score_win.px[1][1].to_uint()), false);
      ++count;
    }

    if (x == w - 1) {
      x = 0;
      ++y;
    } else {
      ++x;
    }
  }

  WriteRecord(corners, kFastTerminatorRecord, true);
  corner_count = count;
  status = framing_error ? kFastStatusFraming : 0u;
}
