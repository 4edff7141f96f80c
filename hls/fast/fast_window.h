#pragma once
// The storage shapes of the FAST kernel as explicit types: the 6-row pixel line buffer, the 7x7 pixel window,
// the 2-row score line buffer and the 3x3 score window. Each one takes one new column per clock.

#include "hls/common/hls_compat.h"

// ROWS previous lines of COLS entries. ShiftColumn(x, v, col) returns the column at x from the oldest line
// (col[0]) to the newest (col[ROWS - 1]) followed by v (col[ROWS]), and pushes v into the column.
// One read and one write per line per call, at the same address: a simple dual-port RAM per line.
template <typename T, int ROWS, int COLS>
struct LineBuffer {
  T line[ROWS][COLS];

  // One RAM per line; every ShiftColumn touches a different column than the previous one (width >= 2), so the
  // read-after-write across iterations is a false dependence. (Width 1 would make it real, but then no centre
  // is valid and nothing reaches the output.)
  LineBuffer() {
#pragma HLS ARRAY_PARTITION variable = line complete dim = 1
#pragma HLS BIND_STORAGE variable = line type = ram_s2p impl = bram
  }

  void ShiftColumn(unsigned x, T value, T col[ROWS + 1]) {
#pragma HLS INLINE
#pragma HLS DEPENDENCE variable = line inter false
    for (int r = 0; r < ROWS; ++r) {
#pragma HLS UNROLL
      col[r] = line[r][x];
    }
    for (int r = 0; r < ROWS - 1; ++r) {
#pragma HLS UNROLL
      line[r][x] = col[r + 1];
    }
    line[ROWS - 1][x] = value;
    col[ROWS] = value;
  }
};

// N x N registers; px[r][c] with r = 0 the oldest line and c = N - 1 the newest column.
template <typename T, int N>
struct Window {
  T px[N][N];

  Window() {
#pragma HLS ARRAY_PARTITION variable = px complete dim = 0
  }

  void ShiftIn(const T col[N]) {
#pragma HLS INLINE
    for (int r = 0; r < N; ++r) {
#pragma HLS UNROLL
      for (int c = 0; c < N - 1; ++c) {
#pragma HLS UNROLL
        px[r][c] = px[r][c + 1];
      }
      px[r][N - 1] = col[r];
    }
  }
};
