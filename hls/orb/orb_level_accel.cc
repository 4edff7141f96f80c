#include "hls/orb/orb_level_accel.h"

#include "hls/fast/fast_stage.h"

// Theory of operation (docs/kernels/orb.md, "HLS kernels", has the full story).
//
// Dataflow: ReadLevel (m_axi -> row words) -> LevelPass (one II=1 loop) -> WriteCorners / WriteRows (blur) /
// WriteRows (next level). LevelPass is fast_accel's linear-raster pass (hls/fast/fast_accel.cc) around the same
// FAST + NMS stage (hls/fast/fast_stage.h), with two more consumers of the stage's entering pixel column:
//   cycle t, pixel (x, y) enters                      -> the stage's 7x7 window whose bottom-right pixel is (x, y)
//   FAST score and blur output of centre (x-3, y-3)   (raster index t - 3w - 3; one row up when x < 3)
//   NMS decision for centre t - 4w - 4                (the stage's, kept inside the corner window [edge, size-edge))
//   resize: the pixel itself and the previous one     (horizontal taps), the Q8 line of the previous row (vertical)
// The blur is computed vertical-first (a Q8 column sum per entering column, then a 7-tap sum over a register
// window of column sums): the integer result is the same as horizontal-first because nothing is rounded before the
// final (v + 2^15) >> 16. Reflect-101 at the borders is a per-row / per-column choice of window positions, which is
// why the linear raster's line wrap needs no special case: reflected positions always lie in the centre's row.
// The loop runs w*h + 3w + 3 cycles (the blur of the last row needs 3 rows and 3 columns of flush).
//
// The resize tables are expanded at load time into per-source-column / per-source-row entries (does an output
// column / row complete here, with which weight), so the pass looks them up by its own counters and has no
// data-dependent address recurrence. INTER_LINEAR_EXACT downscaling completes an output column at source column
// index0 + 1 (index0 when weight1 = 0), strictly increasing for a 1.2 ratio: at most one per source column.

namespace {

using fast_kernel::FastStage;
using fast_kernel::Pixel;
using fast_kernel::StageDecision;
using Q8 = ap_uint<17>;  // horizontal / vertical Q8 sums (<= 255 * 256)

constexpr unsigned kBlurTaps[7] = {18, 34, 48, 56, 48, 34, 18};

// Per source column / row: does an output sample complete here, and its weight1 (0..256).
struct ResizeTap {
  ap_uint<1> emit;
  ap_uint<9> weight1;
};

struct CornerToken {
  ap_uint<32> record;
  ap_uint<1> last;  // the end-of-frame token: record carries nothing
};

// reflect-101 of i into [0, n), for |i| < n (the 3-pixel reach with n >= 7).
inline int Reflect101(int i, int n) {
#pragma HLS INLINE
  return i < 0 ? -i : (i >= n ? 2 * n - 2 - i : i);
}

// Reads the coefficient words and fills the per-source tables. Returns false for a table orb_level cannot run.
bool LoadResizeTables(const ap_uint<64>* coef, unsigned w, unsigned h, unsigned nw, unsigned nh,
                      ResizeTap col_tap[kOrbLevelMaxWidth], ResizeTap row_tap[kOrbLevelMaxHeight], unsigned* loops) {
  const unsigned longest = w > h ? w : h;
clear:
  for (unsigned i = 0; i < longest; ++i) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 7 max = 2048
    if (i < w) col_tap[i].emit = 0;
    if (i < h) row_tap[i].emit = 0;
  }
  bool ok = true;
  int last_col = -1;
  int last_row = -1;
  const unsigned words = nw + nh;
  ap_uint<64> pair = 0;
load:
  for (unsigned i = 0; i < words; ++i) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 2 max = 4096
    if ((i & 1u) == 0) pair = coef[i >> 1];
    const unsigned word = (i & 1u) ? static_cast<unsigned>(pair.range(63, 32)) : static_cast<unsigned>(pair.range(31, 0));
    const bool is_col = i < nw;
    const unsigned src_size = is_col ? w : h;
    const unsigned i0 = OrbCoefIndex0(word);
    const unsigned w1 = OrbCoefWeight1(word);
    const unsigned at = w1 != 0 ? i0 + 1 : i0;  // the source sample that completes this output
    const int prev = is_col ? last_col : last_row;
    if (w1 > 256 || at >= src_size || static_cast<int>(at) <= prev) {
      ok = false;
    } else if (is_col) {
      col_tap[at].emit = 1;
      col_tap[at].weight1 = w1;
      last_col = static_cast<int>(at);
    } else {
      row_tap[at].emit = 1;
      row_tap[at].weight1 = w1;
      last_row = static_cast<int>(at);
    }
  }
  *loops = longest + words;
  return ok;
}

void ReadLevel(const ap_uint<64>* src, unsigned stride_words, unsigned w, unsigned h, hls::stream<ap_uint<64>>& out) {
  const unsigned row_words = (w + 7) / 8;
rows:
  for (unsigned y = 0; y < h; ++y) {
#pragma HLS LOOP_TRIPCOUNT min = 7 max = 2048
  words:
    for (unsigned i = 0; i < row_words; ++i) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 256
      out.write(src[y * stride_words + i]);
    }
  }
}

void LevelPass(hls::stream<ap_uint<64>>& in, unsigned w, unsigned h, unsigned threshold, unsigned edge, bool resize,
               const ResizeTap col_tap[kOrbLevelMaxWidth], const ResizeTap row_tap[kOrbLevelMaxHeight],
               hls::stream<CornerToken>& corners_out, hls::stream<Pixel>& blur_out, hls::stream<Pixel>& next_out) {
  const unsigned pixels = w * h;
  const unsigned total = pixels + 3 * w + 3;
  const unsigned blur_start = 3 * w + 3;  // first cycle whose blur centre is pixel 0

  FastStage<kOrbLevelMaxWidth> fast(w, h, threshold);  // its line buffers hold kOrbLevelMaxWidth
  Q8 column_sums[7];  // blur: Q8 vertical sums of the last 7 entering columns, [6] newest
#pragma HLS ARRAY_PARTITION variable = column_sums complete
  Q8 resize_line[kOrbLevelMaxWidth];  // resize: horizontal Q8 samples of the previous source row
#pragma HLS BIND_STORAGE variable = resize_line type = ram_s2p impl = bram
#pragma HLS DEPENDENCE variable = resize_line inter false

  unsigned x = 0;
  unsigned y = 0;
  unsigned next_col = 0;  // output column of the resize within the current source row
  Pixel prev_pixel = 0;   // the pixel left of (x, y) in the same row
  ap_uint<64> word = 0;
  for (int k = 0; k < 7; ++k) column_sums[k] = 0;

pass:
  for (unsigned t = 0; t < total; ++t) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 73 max = 4200451 avg = 308883
    Pixel pixel = 0;
    if (t < pixels) {
      if ((x & 7u) == 0) word = in.read();
      pixel = static_cast<unsigned>(word.range(8 * (x & 7u) + 7, 8 * (x & 7u)));
    }

    Pixel col[7];  // rows y-6 .. y of column x, shared by FAST and the blur
#pragma HLS ARRAY_PARTITION variable = col complete
    const StageDecision decision = fast.Step(t, x, y, pixel, col);
    const unsigned cx = decision.x;
    const unsigned cy = decision.y;
    if (decision.kept && cx >= edge && cx + edge < w && cy >= edge && cy + edge < h) {
      CornerToken token;
      token.record = OrbPackCorner(cx, cy, decision.score.to_uint());
      token.last = 0;
      corners_out.write(token);
    }

    // Blur, vertical half: the column entering now, centred on row y - 3, rows reflected into [0, h).
    {
      const int cr = static_cast<int>(y) - 3;
      unsigned sum = 0;
      for (int k = 0; k < 7; ++k) {
#pragma HLS UNROLL
        const int sel = Reflect101(cr - 3 + k, static_cast<int>(h)) - (cr - 3);  // 0..6 whenever 0 <= cr < h
        const int idx = sel < 0 ? 0 : (sel > 6 ? 6 : sel);
        sum += kBlurTaps[k] * col[idx].to_uint();
      }
      for (int k = 0; k < 6; ++k) {
#pragma HLS UNROLL
        column_sums[k] = column_sums[k + 1];
      }
      column_sums[6] = sum;
    }
    // Blur, horizontal half, for the centre at raster index t - 3w - 3.
    if (t >= blur_start) {
      const int cx = x >= 3 ? static_cast<int>(x) - 3 : static_cast<int>(x + w) - 3;
      unsigned v = 0;
      for (int k = 0; k < 7; ++k) {
#pragma HLS UNROLL
        const int sel = Reflect101(cx - 3 + k, static_cast<int>(w)) - (cx - 3);
        const int idx = sel < 0 ? 0 : (sel > 6 ? 6 : sel);
        v += kBlurTaps[k] * column_sums[idx].to_uint();
      }
      blur_out.write(Pixel((v + (1u << 15)) >> 16));
    }

    // Resize: taps (x-1, x) horizontally, (previous row, this row) vertically, completed where the tables say.
    if (resize && t < pixels) {
      if (x == 0) next_col = 0;
      const ResizeTap ct = col_tap[x];
      const ResizeTap rt = row_tap[y];
      if (ct.emit) {
        const unsigned c1 = ct.weight1.to_uint();
        const unsigned hq = c1 != 0 ? prev_pixel.to_uint() * (256 - c1) + pixel.to_uint() * c1 : pixel.to_uint() * 256;
        if (rt.emit) {
          const unsigned r1 = rt.weight1.to_uint();
          const unsigned v = r1 != 0 ? resize_line[next_col].to_uint() * (256 - r1) + hq * r1 : hq * 256;
          next_out.write(Pixel((v + (1u << 15)) >> 16));
        }
        resize_line[next_col] = hq;
        ++next_col;
      }
    }
    prev_pixel = pixel;

    if (x == w - 1) {
      x = 0;
      ++y;
    } else {
      ++x;
    }
  }
  CornerToken end;
  end.record = 0;
  end.last = 1;
  corners_out.write(end);
}

void WriteCorners(hls::stream<CornerToken>& in, ap_uint<64>* corners, unsigned capacity, unsigned* count) {
  unsigned found = 0;  // corners seen; the first `capacity` of them are written
  ap_uint<64> pair = 0;
  bool done = false;
corners:
  while (!done) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 65536
    const CornerToken token = in.read();
    if (token.last) {
      done = true;
      const unsigned written = found < capacity ? found : capacity;
      if ((written & 1u) != 0) corners[written >> 1] = pair;  // odd: the last record with a zero upper half
    } else {
      if (found < capacity) {
        if ((found & 1u) == 0) {
          pair = token.record.to_uint64();
        } else {
          pair.range(63, 32) = token.record.to_uint64();
          corners[found >> 1] = pair;
        }
      }
      ++found;
    }
  }
  *count = found;
}

// Packs a raster of `w` x `h` pixels into whole 64-bit words per row.
void WriteRows(hls::stream<Pixel>& in, ap_uint<64>* dst, unsigned stride_words, unsigned w, unsigned h) {
  const unsigned row_words = (w + 7) / 8;
  ap_uint<64> word = 0;
rows:
  for (unsigned y = 0; y < h; ++y) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 2048
  pixels:
    for (unsigned i = 0; i < row_words * 8; ++i) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 8 max = 2048
      const Pixel p = i < w ? in.read() : Pixel(0);
      word.range(8 * (i & 7u) + 7, 8 * (i & 7u)) = p.to_uint64();
      if ((i & 7u) == 7) dst[y * stride_words + (i >> 3)] = word;
    }
  }
}

void RunPass(const ap_uint<64>* src, unsigned src_words, unsigned w, unsigned h, unsigned threshold, unsigned edge,
             ap_uint<64>* corners, unsigned capacity, ap_uint<64>* blur, unsigned blur_words, ap_uint<64>* next,
             unsigned next_words, unsigned nw, unsigned nh, const ResizeTap col_tap[kOrbLevelMaxWidth],
             const ResizeTap row_tap[kOrbLevelMaxHeight], unsigned* count) {
#pragma HLS DATAFLOW
  hls::stream<ap_uint<64>> level_words("level_words");
  hls::stream<CornerToken> corner_tokens("corner_tokens");
  hls::stream<Pixel> blur_pixels("blur_pixels");
  hls::stream<Pixel> next_pixels("next_pixels");
#pragma HLS STREAM variable = level_words depth = 64
#pragma HLS STREAM variable = corner_tokens depth = 64
#pragma HLS STREAM variable = blur_pixels depth = 64
#pragma HLS STREAM variable = next_pixels depth = 64
  ReadLevel(src, src_words, w, h, level_words);
  LevelPass(level_words, w, h, threshold, edge, nw != 0, col_tap, row_tap, corner_tokens, blur_pixels, next_pixels);
  WriteCorners(corner_tokens, corners, capacity, count);
  WriteRows(blur_pixels, blur, blur_words, w, h);
  WriteRows(next_pixels, next, next_words, nw, nw != 0 ? nh : 0);
}

}  // namespace

void orb_level_accel(const ap_uint<64>* src, ap_uint<32> src_stride, ap_uint<32> width, ap_uint<32> height,
                     ap_uint<32> threshold, ap_uint<32> edge, ap_uint<64>* corners, ap_uint<32> corner_capacity,
                     ap_uint<64>* blur, ap_uint<32> blur_stride, ap_uint<64>* next, ap_uint<32> next_stride,
                     ap_uint<32> next_width, ap_uint<32> next_height, const ap_uint<64>* coef,
                     ap_uint<32>& corner_count, ap_uint<32>& status, ap_uint<32>& cycles) {
  // One 64-bit AXI4 master for all five buffers (the contract: one master per IP, bursts of <= 16 beats).
#pragma HLS INTERFACE mode = m_axi port = src bundle = gmem offset = slave max_read_burst_length = 16 max_write_burst_length = 16 depth = 524288
#pragma HLS INTERFACE mode = m_axi port = corners bundle = gmem offset = slave depth = 32768
#pragma HLS INTERFACE mode = m_axi port = blur bundle = gmem offset = slave depth = 524288
#pragma HLS INTERFACE mode = m_axi port = next bundle = gmem offset = slave depth = 524288
#pragma HLS INTERFACE mode = m_axi port = coef bundle = gmem offset = slave depth = 2048
#pragma HLS INTERFACE mode = s_axilite port = src bundle = control
#pragma HLS INTERFACE mode = s_axilite port = src_stride bundle = control
#pragma HLS INTERFACE mode = s_axilite port = width bundle = control
#pragma HLS INTERFACE mode = s_axilite port = height bundle = control
#pragma HLS INTERFACE mode = s_axilite port = threshold bundle = control
#pragma HLS INTERFACE mode = s_axilite port = edge bundle = control
#pragma HLS INTERFACE mode = s_axilite port = corners bundle = control
#pragma HLS INTERFACE mode = s_axilite port = corner_capacity bundle = control
#pragma HLS INTERFACE mode = s_axilite port = blur bundle = control
#pragma HLS INTERFACE mode = s_axilite port = blur_stride bundle = control
#pragma HLS INTERFACE mode = s_axilite port = next bundle = control
#pragma HLS INTERFACE mode = s_axilite port = next_stride bundle = control
#pragma HLS INTERFACE mode = s_axilite port = next_width bundle = control
#pragma HLS INTERFACE mode = s_axilite port = next_height bundle = control
#pragma HLS INTERFACE mode = s_axilite port = coef bundle = control
#pragma HLS INTERFACE mode = s_axilite port = corner_count bundle = control
#pragma HLS INTERFACE mode = s_axilite port = status bundle = control
#pragma HLS INTERFACE mode = s_axilite port = cycles bundle = control
#pragma HLS INTERFACE mode = s_axilite port = return bundle = control

  const unsigned w = width.to_uint();
  const unsigned h = height.to_uint();
  const unsigned nw = next_width.to_uint();
  const unsigned nh = nw != 0 ? next_height.to_uint() : 0;
  corner_count = 0;
  cycles = 0;
  const unsigned param_status =
      OrbLevelParamStatus(src_stride.to_uint(), w, h, threshold.to_uint(), edge.to_uint(), blur_stride.to_uint(),
                          next_stride.to_uint(), nw, nh);
  if (param_status != 0) {
    status = param_status;
    return;
  }

  static ResizeTap col_tap[kOrbLevelMaxWidth];
  static ResizeTap row_tap[kOrbLevelMaxHeight];
  unsigned table_loops = 0;
  if (nw != 0 && !LoadResizeTables(coef, w, h, nw, nh, col_tap, row_tap, &table_loops)) {
    status = kOrbLevelStatusBadSize;
    cycles = table_loops;
    return;
  }

  unsigned count = 0;
  RunPass(src, src_stride.to_uint() / 8, w, h, threshold.to_uint(), edge.to_uint(), corners,
          corner_capacity.to_uint(), blur, blur_stride.to_uint() / 8, next, next_stride.to_uint() / 8, nw, nh, col_tap,
          row_tap, &count);
  corner_count = count;
  status = count > corner_capacity.to_uint() ? kOrbLevelStatusOverflow : 0u;
  cycles = table_loops + w * h + 3 * w + 3;
}
