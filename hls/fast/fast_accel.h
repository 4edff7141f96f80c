#pragma once
// FAST-9/16 corner detector with 3x3 non-maximum suppression, as synthesizable HLS C++ (top function of the
// fast_accel IP). Bit-exact with covis::DetectFast9 (and therefore cv::FAST(t, NMS)): same corners, same scores,
// raster order.
//
// Consumes exactly width*height pixel beats and emits the kept corners followed by one terminator record
// (fast_types.h). On a bad width/height/threshold it sets the status bits, consumes nothing and emits only the
// terminator. A framing error (TUSER/TLAST misplaced) is flagged in status; the frame is processed regardless.

#include "hls/fast/fast_types.h"

void fast_accel(hls::stream<FastPixelBeat>& src, hls::stream<FastCornerBeat>& corners, ap_uint<32> width,
                ap_uint<32> height, ap_uint<32> threshold, ap_uint<32>& corner_count, ap_uint<32>& status);
