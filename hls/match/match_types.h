#pragma once
// Types and limits of the match_accel kernel (synthesizable; shared by the kernel and its host wrapper).
// The stream format is described in drivers/match/match_records.h and docs/kernels/match.md.

#include "hls/common/hls_compat.h"

// One 64-bit AXI4-Stream beat of `src` (descriptor bytes) and `knn` ({distance, train index}); TUSER on knn marks
// rank 0 of a query.
typedef ap_axiu<64, 1, 0, 0> MatchBeat;

// Build parameters (the RTL's LANES / TRAIN_WORDS; keep them equal for cosimulation).
#ifndef MATCH_LANES
#define MATCH_LANES 26
#endif
#ifndef MATCH_L2_LANES
#define MATCH_L2_LANES 12
#endif
#ifndef MATCH_TRAIN_WORDS
#define MATCH_TRAIN_WORDS 4096
#endif

constexpr int kMatchLanes = MATCH_LANES;        // Hamming lanes = Hamming batch size
constexpr int kMatchL2Lanes = MATCH_L2_LANES;   // squared-L2 lanes = L2 batch size (32 bytes per step each)
constexpr int kMatchTrainWords = MATCH_TRAIN_WORDS;      // 256-bit words
constexpr int kMatchMaxK = 4;
constexpr int kMatchHammingBytes = 32;
constexpr int kMatchMaxL2Dims = 352;
constexpr int kMatchQueryDepth = 11;    // 256-bit words of a 352-byte row
static_assert(kMatchL2Lanes <= kMatchLanes, "L2 lanes share the k-best lists of the first Hamming lanes");

// STATUS bits, as in hw/ip/match/data/match.regs.json.
constexpr unsigned kMatchStatusBadNTrain = 1u << 0;
constexpr unsigned kMatchStatusBadNQuery = 1u << 1;
constexpr unsigned kMatchStatusBadK = 1u << 2;
constexpr unsigned kMatchStatusBadMetric = 1u << 3;
constexpr unsigned kMatchStatusBadDims = 1u << 4;
constexpr unsigned kMatchStatusTrainTooLarge = 1u << 5;
constexpr unsigned kMatchStatusNoTrain = 1u << 6;
constexpr unsigned kMatchStatusFraming = 1u << 7;
constexpr unsigned kMatchFlagKeepTrain = 1u << 0;

// Distance register width: < 2^25 for 352 bytes of squared differences; all ones marks "no neighbour".
constexpr int kMatchDistBits = 26;
typedef ap_uint<kMatchDistBits> MatchDist;
typedef ap_uint<16> MatchIdx;
typedef ap_uint<25> MatchNorm;  // |v|^2 of a row of at most 352 bytes
