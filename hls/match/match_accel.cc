#include "hls/match/match_accel.h"

// Architecture (docs/kernels/match.md), mirrored from the RTL: query-stationary lanes, train broadcast. Hamming
// runs kMatchLanes queries per batch, one 256-bit train row per step; squared L2 runs kMatchL2Lanes queries per
// batch, one 256-bit train word (32 bytes) per step, and computes |q|^2 + |t|^2 - 2 q.t with |t|^2 stored per
// train row at load time and |q|^2 per query at query load. Rows sit in whole 256-bit words of four 64-bit banks.
// The train set stays on chip between calls (flags.keep_train).
//
// The RTL overlaps loading the next batch and emitting the previous one with the scan; this source runs the
// phases of a batch one after the other (its `cycles` output counts them that way). Both give the same beats.

namespace {

ap_uint<64> g_train[4][kMatchTrainWords];
MatchNorm g_norm[kMatchTrainWords];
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

// Sum of the squared bytes of one beat (the norm unit).
unsigned SquaredBytes8(ap_uint<64> v) {
  unsigned sum = 0;
squares:
  for (int i = 0; i < 8; ++i) {
#pragma HLS UNROLL
    const unsigned a = static_cast<unsigned>(v.range(8 * i + 7, 8 * i));
    sum += a * a;
  }
  return sum;
}

// Dot product of the eight bytes of one bank (the RTL's DSP48 products of one lane and their adder tree).
unsigned Dot8(ap_uint<64> q, ap_uint<64> t) {
  unsigned sum = 0;
products:
  for (int i = 0; i < 8; ++i) {
#pragma HLS UNROLL
    sum += static_cast<unsigned>(q.range(8 * i + 7, 8 * i)) * static_cast<unsigned>(t.range(8 * i + 7, 8 * i));
  }
  return sum;
}

// Sorted insertion, all slots in parallel (match_kbest): slot j takes the candidate if it is the first slot
// strictly greater than it, the previous slot's entry if both are greater, else keeps its own. The list always
// keeps the 4 best whatever k is (the k best are its first k slots, which is all the emitter reads).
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

// The phases of a run. Each is inlined into the top: they share its partitioned lane arrays and run one after the
// other, as one function body would.

// Parameter check (status bits 0..6): a nonzero result ends the run before either stream is touched.
unsigned ParamStatus(unsigned nt, unsigned nq, unsigned kk, unsigned m, unsigned d, bool keep) {
#pragma HLS INLINE
  const bool l2 = m == kMatchMetricSquaredL2;
  unsigned err = 0;
  if (nq == 0) err |= kMatchStatusBadNQuery;
  if (kk == 0 || kk > static_cast<unsigned>(kMatchMaxK)) err |= kMatchStatusBadK;
  if (m != kMatchMetricHamming && m != kMatchMetricSquaredL2) err |= kMatchStatusBadMetric;
  if (d == 0 || (m == kMatchMetricHamming && d > static_cast<unsigned>(kMatchHammingBytes)) ||
      (m != kMatchMetricHamming && d > static_cast<unsigned>(kMatchMaxL2Dims))) {
    err |= kMatchStatusBadDims;
  }
  if (keep) {
    if (!g_have_train || g_train_l2 != l2 || g_train_dims != d) err |= kMatchStatusNoTrain;
  } else if (nt == 0) {
    err |= kMatchStatusBadNTrain;
  }
  const unsigned rw = l2 ? (d + 31) / 32 : 1;
  if (err == 0 && !keep && static_cast<uint64_t>(nt) * rw > static_cast<uint64_t>(kMatchTrainWords)) {
    err |= kMatchStatusTrainTooLarge;
  }
  return err;
}

// nt train rows of `beats` beats into the four train banks, |t|^2 of each row into g_norm; records what the train
// memory now holds (for keep_train). Returns the framing bit if a train beat carries TLAST.
unsigned LoadTrain(hls::stream<MatchBeat>& src, unsigned nt, unsigned beats, bool l2, unsigned d) {
#pragma HLS INLINE
  unsigned err = 0;
  g_have_train = false;
  unsigned norm = 0, b = 0, row = 0;
load_train:
  for (unsigned w = 0; w < nt * beats; ++w) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 4 max = 16384
    const MatchBeat beat = src.read();
    if (beat.last) err |= kMatchStatusFraming;  // TLAST belongs to the last query beat
    g_train[w % 4][w / 4] = beat.data;
    norm = (b == 0 ? 0u : norm) + SquaredBytes8(beat.data);
    if (b + 1 == beats) {
      g_norm[row] = norm;
      ++row;
      b = 0;
    } else {
      ++b;
    }
  }
  g_have_train = true;
  g_train_l2 = l2;
  g_train_dims = d;
  g_train_rows = nt;
  return err;
}

// The nb queries of one batch, one per lane. TLAST must sit on the run's last beat (final_batch); returns the
// framing bit otherwise.
unsigned LoadQueries(hls::stream<MatchBeat>& src, unsigned nb, unsigned beats, bool final_batch, bool l2,
                     ap_uint<64> hq[kMatchLanes][4], ap_uint<64> qmem[kMatchL2Lanes][4][kMatchQueryDepth],
                     MatchNorm qn[kMatchL2Lanes]) {
#pragma HLS INLINE
  unsigned err = 0;
  unsigned lane = 0, c = 0, norm = 0;
load_queries:
  for (unsigned w = 0; w < nb * beats; ++w) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 4 max = 528
    const MatchBeat beat = src.read();
    const bool expect_last = final_batch && w + 1 == nb * beats;
    if (static_cast<bool>(beat.last) != expect_last) err |= kMatchStatusFraming;
    if (l2) {
      qmem[lane][c % 4][c / 4] = beat.data;
      norm = (c == 0 ? 0u : norm) + SquaredBytes8(beat.data);
      if (c + 1 == beats) qn[lane] = norm;
    } else {
      hq[lane][c] = beat.data;
    }
    if (c + 1 == beats) {
      c = 0;
      ++lane;
    } else {
      ++c;
    }
  }
  return err;
}

// Empty k-best lists: every slot holds the "no neighbour" sentinel.
void ClearLists(MatchDist best_d[kMatchLanes][kMatchMaxK], MatchIdx best_i[kMatchLanes][kMatchMaxK]) {
#pragma HLS INLINE
init:
  for (int l = 0; l < kMatchLanes; ++l) {
#pragma HLS UNROLL
    for (int j = 0; j < kMatchMaxK; ++j) {
#pragma HLS UNROLL
      best_d[l][j] = MatchDist(kMatchDistEmpty);
      best_i[l][j] = 0;
    }
  }
}

// One 256-bit train word per step past every lane (rows of rw words, contiguous in the banks); each lane inserts
// the distance of a row into its list after the row's last word.
void Scan(unsigned rows, unsigned rw, bool l2, const ap_uint<64> hq[kMatchLanes][4],
          const ap_uint<64> qmem[kMatchL2Lanes][4][kMatchQueryDepth], const MatchNorm qn[kMatchL2Lanes],
          MatchDist best_d[kMatchLanes][kMatchMaxK], MatchIdx best_i[kMatchLanes][kMatchMaxK]) {
#pragma HLS INLINE
  unsigned acc[kMatchL2Lanes];
#pragma HLS ARRAY_PARTITION variable = acc complete
  unsigned t = 0, step = 0;
scan:
  for (unsigned s = 0; s < rows * rw; ++s) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 4096
    ap_uint<64> tw[4];
#pragma HLS ARRAY_PARTITION variable = tw complete
    for (int b = 0; b < 4; ++b) {
#pragma HLS UNROLL
      tw[b] = g_train[b][s];  // rows are contiguous: word s is word `step` of row t
    }
    const bool first = step == 0;
    const bool last = step + 1 == rw;
    if (l2) {
    l2_lanes:
      for (int l = 0; l < kMatchL2Lanes; ++l) {
#pragma HLS UNROLL
        const unsigned part = Dot8(qmem[l][0][step], tw[0]) + Dot8(qmem[l][1][step], tw[1]) +
                              Dot8(qmem[l][2][step], tw[2]) + Dot8(qmem[l][3][step], tw[3]);
        acc[l] = (first ? 0u : acc[l]) + part;
        if (last) {
          const unsigned dist = static_cast<unsigned>(qn[l]) + static_cast<unsigned>(g_norm[t]) - 2u * acc[l];
          Insert(best_d[l], best_i[l], MatchDist(dist), MatchIdx(t));
        }
      }
    } else {
    ham_lanes:
      for (int l = 0; l < kMatchLanes; ++l) {
#pragma HLS UNROLL
        const unsigned dist = Popcount64(hq[l][0] ^ tw[0]) + Popcount64(hq[l][1] ^ tw[1]) +
                              Popcount64(hq[l][2] ^ tw[2]) + Popcount64(hq[l][3] ^ tw[3]);
        Insert(best_d[l], best_i[l], MatchDist(dist), MatchIdx(t));
      }
    }
    if (last) {
      step = 0;
      ++t;
    } else {
      ++step;
    }
  }
}

// kk beats per query of the batch, rank 0 first (TUSER), TLAST on the run's last beat; a sentinel slot becomes
// the all-ones "no neighbour" beat, any other slot {distance, train_base + index}.
void Emit(hls::stream<MatchBeat>& knn, unsigned nb, unsigned kk, bool final_batch, unsigned train_base,
          const MatchDist best_d[kMatchLanes][kMatchMaxK], const MatchIdx best_i[kMatchLanes][kMatchMaxK]) {
#pragma HLS INLINE
  unsigned out_lane = 0, rank = 0;
emit:
  for (unsigned o = 0; o < nb * kk; ++o) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 104
    MatchBeat beat;
    const MatchDist dist = best_d[out_lane][rank];
    if (static_cast<uint64_t>(dist) == kMatchDistEmpty) {
      beat.data = ap_uint<64>((static_cast<uint64_t>(covis::regs::match::kNoNeighbourBeat) << 32) |
                              covis::regs::match::kNoNeighbourBeat);
    } else {
      const uint64_t index = static_cast<uint32_t>(train_base + static_cast<unsigned>(best_i[out_lane][rank]));
      beat.data = ap_uint<64>((static_cast<uint64_t>(dist) << 32) | index);
    }
    beat.keep = -1;  // every byte valid, as the RTL drives it (an S2MM DMA drops bytes whose TKEEP is low)
    beat.strb = -1;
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
#pragma HLS BIND_STORAGE variable = g_norm type = ram_2p impl = bram

  const unsigned nt = static_cast<unsigned>(n_train);
  const unsigned nq = static_cast<unsigned>(n_query);
  const unsigned kk = static_cast<unsigned>(k);
  const unsigned d = static_cast<unsigned>(dims);
  const bool keep = (static_cast<unsigned>(flags) & kMatchFlagKeepTrain) != 0;
  const bool l2 = static_cast<unsigned>(metric) == kMatchMetricSquaredL2;

  unsigned err = ParamStatus(nt, nq, kk, static_cast<unsigned>(metric), d, keep);
  if (err != 0) {
    status = err;
    cycles = 0;
    return;
  }
  const unsigned rw = l2 ? (d + 31) / 32 : 1;  // 256-bit words per row
  const unsigned beats = 4 * rw;               // stream beats per row

  unsigned iterations = 0;
  if (!keep) {
    err |= LoadTrain(src, nt, beats, l2, d);
    iterations += nt * beats;
  }
  const unsigned rows = g_train_rows;

  // Lane state of one batch. Hamming lanes: the 256-bit query in four words. L2 lanes: the query store (bank b of
  // word a holds beat 4a+b) and |q|^2. Lanes l < kMatchL2Lanes share their k-best list between the two metrics.
  ap_uint<64> hq[kMatchLanes][4];
#pragma HLS ARRAY_PARTITION variable = hq complete dim = 0
  ap_uint<64> qmem[kMatchL2Lanes][4][kMatchQueryDepth];
#pragma HLS ARRAY_PARTITION variable = qmem dim = 1 complete
#pragma HLS ARRAY_PARTITION variable = qmem dim = 2 complete
#pragma HLS BIND_STORAGE variable = qmem type = ram_2p impl = bram
  MatchNorm qn[kMatchL2Lanes];
#pragma HLS ARRAY_PARTITION variable = qn complete
  MatchDist best_d[kMatchLanes][kMatchMaxK];
  MatchIdx best_i[kMatchLanes][kMatchMaxK];
#pragma HLS ARRAY_PARTITION variable = best_d complete dim = 0
#pragma HLS ARRAY_PARTITION variable = best_i complete dim = 0

  const unsigned lanes = l2 ? static_cast<unsigned>(kMatchL2Lanes) : static_cast<unsigned>(kMatchLanes);
batches:
  for (unsigned q0 = 0; q0 < nq; q0 += lanes) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 1024
    const unsigned nb = nq - q0 < lanes ? nq - q0 : lanes;
    const bool final_batch = q0 + nb == nq;
    err |= LoadQueries(src, nb, beats, final_batch, l2, hq, qmem, qn);
    ClearLists(best_d, best_i);
    Scan(rows, rw, l2, hq, qmem, qn, best_d, best_i);
    Emit(knn, nb, kk, final_batch, static_cast<unsigned>(train_base), best_d, best_i);
    iterations += nb * beats + rows * rw + nb * kk;
  }

  status = err;
  cycles = iterations;
}
