#include "hls/fast/fast_accel.h"

#include "hls/fast/fast_stage.h"

// Theory of operation (docs/kernels/fast.md has the full story).
//
// The kernel is one II=1 loop over the raster plus a flush of width + 1 cycles, each iteration one step of the
// linear-raster FAST + NMS stage (fast_stage.h, shared with orb_level_accel): pixel (x, y) enters at cycle t and
// the stage decides the NMS centre t - 4w - 4. The last possible corner, (w-4, h-4), is decided at cycle
// (h+1)*w, hence the flush.
//
// For width < 7 or height < 7 no centre is valid, so nothing is emitted; the kernel still consumes the frame.

namespace {

using fast_kernel::FastStage;
using fast_kernel::Pixel;
using fast_kernel::StageDecision;

void WriteRecord(hls::stream<FastCornerBeat>& out, ap_uint<32> data, bool last) {
#pragma HLS INLINE
  FastCornerBeat beat;
  beat.data = data;
  beat.keep = -1;  // every byte valid, as the RTL drives it (an S2MM DMA drops bytes whose TKEEP is low)
  beat.strb = -1;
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
  const unsigned pixels = w * h;
  const unsigned total = pixels + w + 1;  // raster + flush up to the decision for the last centre

  FastStage<kFastMaxWidth> fast(w, h, threshold.to_uint());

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

    Pixel col[7];  // the stage's entering pixel column, not needed here
#pragma HLS ARRAY_PARTITION variable = col complete
    const StageDecision decision = fast.Step(t, x, y, pixel, col);
    if (decision.kept) {
      WriteRecord(corners, FastPackCorner(decision.x, decision.y, decision.score.to_uint()), false);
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
