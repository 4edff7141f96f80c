#pragma once
// Exact k-NN descriptor matching as synthesizable HLS C++ (top function of the match_accel IP): the same
// algorithm, stream format, status bits and results as the RTL (hw/ip/match/rtl), bit for bit equal to
// covis::match::GoldenKnn.
//
// src carries n_train train rows (unless flags.keep_train, which reuses the train set of the previous call), then
// n_query query rows; knn receives k {distance, index + train_base} beats per query. Bad parameters set status
// bits 0..6 and return without touching either stream. `cycles` counts the kernel's pipeline iterations at II=1
// (stream beats plus scan steps): the schedule the RTL follows, not a measurement of a Vitis build.

#include "hls/match/match_types.h"

void match_accel(hls::stream<MatchBeat>& src, hls::stream<MatchBeat>& knn, ap_uint<32> n_train, ap_uint<32> n_query,
                 ap_uint<32> k, ap_uint<32> metric, ap_uint<32> dims, ap_uint<32> train_base, ap_uint<32> flags,
                 ap_uint<32>& status, ap_uint<32>& cycles);
