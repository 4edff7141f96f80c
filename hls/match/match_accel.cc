#include "hls/match/match_accel.h"

// Architecture (docs/kernels/match.md): query-stationary lanes. kMatchLanes queries sit in lane-local query
// stores; every train word is read once per batch and broadcast to all lanes, each of which keeps its own sorted
// k-best list. The train set stays in on-chip memory between calls (flags.keep_train).

namespace {

// Train memory: four 64-bit banks so that a load writes one word per beat and a Hamming scan reads 256 bits.
ap_uint<64> g_train[4][kMatchTrainWords];
bool g_have_train = false;
bool g_train_l2 = false;
unsigned g_train_dims = 0;
unsigned g_train_rows = 0;

unsigned Popcount64(ap_uint<64> x) {
  unsigned n = 0;
popcount:
  for (int i = 0; i < 64; ++i) {
#pragma HLS UNROLL
    n += x[i] ? 1u : 0u;
  }
  return n;
}

unsigned SquaredDiff8(ap_uint<64> q, ap_uint<64> t) {
  unsigned sum = 0;
squares:
  for (int i = 0; i < 8; ++i) {
#pragma HLS UNROLL
    const unsigned a = static_cast<unsigned>(q.range(8 * i + 7, 8 * i));
    const unsigned b = static_cast<unsigned>(t.range(8 * i + 7, 8 * i));
    const unsigned d = a > b ? a - b : b - a;
    sum += d * d;
  }
  return sum;
}

// Sorted insertion, all slots in parallel (as the RTL's stage D): slot j takes the candidate if it is the first
// slot strictly greater than it, the previous slot's entry if both are greater, else keeps its own. Slots at or
// beyond k hold distance 0 and therefore never change.
void Insert(MatchDist dist[kMatchMaxK], MatchIdx idx[kMatchMaxK], MatchDist cand, MatchIdx cand_idx) {
  bool le[kMatchMaxK];
#pragma HLS ARRAY_PARTITION variable = le complete
  for (int j = 0; j < kMatchMaxK; ++j) {
#pragma HLS UNROLL
    le[j] = static_cast<uint64_t>(dist[j]) <= static_cast<uint64_t>(cand);
  }
shift:
  for (int j = kMatchMaxK - 1; j >= 0; --j) {
#pragma HLS UNROLL
    if (!le[j]) {
      if (j == 0 || le[j - 1]) {
        dist[j] = cand;
        idx[j] = cand_idx;
      } else {
        dist[j] = dist[j - 1];
        idx[j] = idx[j - 1];
      }
    }
  }
}

}  // namespace

void match_accel(hls::stream<MatchBeat>& src, hls::stream<MatchBeat>& knn, ap_uint<32> n_train, ap_uint<32> n_query,
                 ap_uint<32> k, ap_uint<32> metric, ap_uint<32> dims, ap_uint<32> train_base, ap_uint<32> flags,
                 ap_uint<32>& status, ap_uint<32>& cycles) {
#pragma HLS INTERFACE mode = axis port = src
#pragma HLS INTERFACE mode = axis port = knn
#pragma HLS INTERFACE mode = s_axilite port = n_train bundle = control
#pragma HLS INTERFACE mode = s_axilite port = n_query bundle = control
#pragma HLS INTERFACE mode = s_axilite port = k bundle = control
#pragma HLS INTERFACE mode = s_axilite port = metric bundle = control
#pragma HLS INTERFACE mode = s_axilite port = dims bundle = control
#pragma HLS INTERFACE mode = s_axilite port = train_base bundle = control
#pragma HLS INTERFACE mode = s_axilite port = flags bundle = control
#pragma HLS INTERFACE mode = s_axilite port = status bundle = control
#pragma HLS INTERFACE mode = s_axilite port = cycles bundle = control
#pragma HLS INTERFACE mode = s_axilite port = return bundle = control
#pragma HLS ARRAY_PARTITION variable = g_train dim = 1 complete
#pragma HLS BIND_STORAGE variable = g_train type = ram_2p impl = bram

  const unsigned nt = static_cast<unsigned>(n_train);
  const unsigned nq = static_cast<unsigned>(n_query);
  const unsigned kk = static_cast<unsigned>(k);
  const unsigned m = static_cast<unsigned>(metric);
  const unsigned d = static_cast<unsigned>(dims);
  const bool keep = (static_cast<unsigned>(flags) & kMatchFlagKeepTrain) != 0;
  const bool l2 = m == 1;

  unsigned err = 0;
  if (nq == 0) err |= kMatchStatusBadNQuery;
  if (kk == 0 || kk > static_cast<unsigned>(kMatchMaxK)) err |= kMatchStatusBadK;
  if (m > 1) err |= kMatchStatusBadMetric;
  if (d == 0 || (m == 0 && d > static_cast<unsigned>(kMatchHammingBytes)) ||
      (m != 0 && d > static_cast<unsigned>(kMatchMaxL2Dims))) {
    err |= kMatchStatusBadDims;
  }
  if (keep) {
    if (!g_have_train || g_train_l2 != l2 || g_train_dims != d) err |= kMatchStatusNoTrain;
  } else if (nt == 0) {
    err |= kMatchStatusBadNTrain;
  }
  const unsigned words = l2 ? (d + 7) / 8 : 4;
  if (err == 0 && !keep && static_cast<uint64_t>(nt) * words > static_cast<uint64_t>(kMatchTrainWords64)) {
    err |= kMatchStatusTrainTooLarge;
  }
  if (err != 0) {
    status = err;
    cycles = 0;
    return;
  }

  unsigned iterations = 0;
  unsigned rows = nt;
  if (!keep) {
    g_have_train = false;
  load_train:
    for (unsigned w = 0; w < nt * words; ++w) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 4 max = 16384
      const MatchBeat beat = src.read();
      if (beat.last) err |= kMatchStatusFraming;  // TLAST belongs to the last query word
      g_train[w % 4][w / 4] = beat.data;
    }
    iterations += nt * words;
    g_have_train = true;
    g_train_l2 = l2;
    g_train_dims = d;
    g_train_rows = nt;
  } else {
    rows = g_train_rows;
  }

  // Lane state: query store (bank b holds 64-bit word 4a+b at address a), accumulator, k-best list.
  ap_uint<64> qmem[kMatchLanes][4][kMatchQueryDepth];
#pragma HLS ARRAY_PARTITION variable = qmem dim = 1 complete
#pragma HLS ARRAY_PARTITION variable = qmem dim = 2 complete
#pragma HLS BIND_STORAGE variable = qmem type = ram_1p impl = lutram
  MatchDist best_d[kMatchLanes][kMatchMaxK];
  MatchIdx best_i[kMatchLanes][kMatchMaxK];
  MatchDist acc[kMatchLanes];
#pragma HLS ARRAY_PARTITION variable = best_d complete dim = 0
#pragma HLS ARRAY_PARTITION variable = best_i complete dim = 0
#pragma HLS ARRAY_PARTITION variable = acc complete

  const unsigned steps = l2 ? words : 1;  // scan steps per train row: L2 one 64-bit word, Hamming 256 bits
batches:
  for (unsigned q0 = 0; q0 < nq; q0 += kMatchLanes) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 1024
    const unsigned nb = nq - q0 < static_cast<unsigned>(kMatchLanes) ? nq - q0 : static_cast<unsigned>(kMatchLanes);
    const bool final_batch = q0 + nb == nq;

    unsigned lane = 0, c = 0;
  load_queries:
    for (unsigned w = 0; w < nb * words; ++w) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 4 max = 1408
      const MatchBeat beat = src.read();
      const bool expect_last = final_batch && w + 1 == nb * words;
      if (static_cast<bool>(beat.last) != expect_last) err |= kMatchStatusFraming;
      qmem[lane][c % 4][c / 4] = beat.data;
      if (c + 1 == words) {
        c = 0;
        ++lane;
      } else {
        ++c;
      }
    }

  init:
    for (int l = 0; l < kMatchLanes; ++l) {
#pragma HLS UNROLL
      for (int j = 0; j < kMatchMaxK; ++j) {
#pragma HLS UNROLL
        best_d[l][j] = static_cast<unsigned>(j) < kk ? MatchDist(MatchDist::kMask) : MatchDist(0);
        best_i[l][j] = 0;
      }
      acc[l] = 0;
    }

    unsigned t = 0, step = 0, addr64 = 0;
  scan:
    for (unsigned s = 0; s < rows * steps; ++s) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 16384
      ap_uint<64> tw[4];
#pragma HLS ARRAY_PARTITION variable = tw complete
      if (l2) {
        tw[0] = g_train[addr64 % 4][addr64 / 4];
      } else {
        for (int b = 0; b < 4; ++b) {
#pragma HLS UNROLL
          tw[b] = g_train[b][t];
        }
      }
      const bool first = step == 0;
      const bool last = step + 1 == steps;
    lanes:
      for (int l = 0; l < kMatchLanes; ++l) {
#pragma HLS UNROLL
        unsigned part;
        if (l2) {
          part = SquaredDiff8(qmem[l][step % 4][step / 4], tw[0]);
        } else {
          part = Popcount64(qmem[l][0][0] ^ tw[0]) + Popcount64(qmem[l][1][0] ^ tw[1]) +
                 Popcount64(qmem[l][2][0] ^ tw[2]) + Popcount64(qmem[l][3][0] ^ tw[3]);
        }
        const MatchDist dist = (first ? 0u : static_cast<unsigned>(acc[l])) + part;
        acc[l] = dist;
        if (last) Insert(best_d[l], best_i[l], dist, MatchIdx(t));
      }
      ++addr64;
      if (last) {
        step = 0;
        ++t;
      } else {
        ++step;
      }
    }

    unsigned out_lane = 0, rank = 0;
  emit:
    for (unsigned o = 0; o < nb * kk; ++o) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 128
      MatchBeat beat;
      const MatchDist dist = best_d[out_lane][rank];
      if (static_cast<uint64_t>(dist) == MatchDist::kMask) {
        beat.data = ap_uint<64>(~uint64_t{0});
      } else {
        const uint64_t index = static_cast<uint32_t>(static_cast<unsigned>(train_base) +
                                                     static_cast<unsigned>(best_i[out_lane][rank]));
        beat.data = ap_uint<64>((static_cast<uint64_t>(dist) << 32) | index);
      }
      beat.user = rank == 0 ? 1 : 0;
      beat.last = final_batch && o + 1 == nb * kk ? 1 : 0;
      knn.write(beat);
      if (rank + 1 == kk) {
        rank = 0;
        ++out_lane;
      } else {
        ++rank;
      }
    }
    iterations += nb * words + rows * steps + nb * kk;
  }

  status = err;
  cycles = iterations;
}
