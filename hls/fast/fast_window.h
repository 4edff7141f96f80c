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

  void ShiftColumn(unsigned x, T value, T col[ROWS + 1]) {
#pragma HLS INLINE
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
