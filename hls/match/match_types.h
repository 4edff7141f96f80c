#pragma once
// Types and limits of the match_accel kernel (synthesizable; shared by the kernel and its host wrapper).
// The stream format is described in drivers/match/match_records.h and docs/kernels/match.md.

#include "hls/common/hls_compat.h"
#include "regs/match_consts.h"  // generated from hw/ip/match/data/match.regs.json

// One 64-bit AXI4-Stream beat of `src` (descriptor bytes) and `knn` ({distance, train index}); TUSER on knn marks
// rank 0 of a query.
typedef ap_axiu<64, 1, 0, 0> MatchBeat;

// Build parameters (the RTL's LANES / L2_LANES / TRAIN_WORDS; keep them equal for cosimulation).
#ifndef MATCH_LANES
#define MATCH_LANES covis::regs::match::kLanesDefault
#endif
#ifndef MATCH_L2_LANES
#define MATCH_L2_LANES covis::regs::match::kL2LanesDefault
#endif
#ifndef MATCH_TRAIN_WORDS
#define MATCH_TRAIN_WORDS covis::regs::match::kTrainWordsDefault
#endif

constexpr int kMatchLanes = MATCH_LANES;        // Hamming lanes = Hamming batch size
constexpr int kMatchL2Lanes = MATCH_L2_LANES;   // squared-L2 lanes = L2 batch size (32 bytes per step each)
constexpr int kMatchTrainWords = MATCH_TRAIN_WORDS;      // 256-bit words
constexpr int kMatchMaxK = covis::regs::match::kMaxK;
constexpr int kMatchHammingBytes = covis::regs::match::kMaxHammingBytes;
constexpr int kMatchMaxL2Dims = covis::regs::match::kMaxL2Dims;
constexpr int kMatchQueryDepth = (kMatchMaxL2Dims + 31) / 32;  // 256-bit words of the longest L2 row
constexpr unsigned kMatchMetricHamming = covis::regs::match::kMetricHamming;
constexpr unsigned kMatchMetricSquaredL2 = covis::regs::match::kMetricSquaredL2;
static_assert(kMatchL2Lanes <= kMatchLanes, "L2 lanes share the k-best lists of the first Hamming lanes");

// STATUS and FLAGS bits.
constexpr unsigned kMatchStatusBadNTrain = covis::regs::match::kStatusBadNTrain;
constexpr unsigned kMatchStatusBadNQuery = covis::regs::match::kStatusBadNQuery;
constexpr unsigned kMatchStatusBadK = covis::regs::match::kStatusBadK;
constexpr unsigned kMatchStatusBadMetric = covis::regs::match::kStatusBadMetric;
constexpr unsigned kMatchStatusBadDims = covis::regs::match::kStatusBadDims;
constexpr unsigned kMatchStatusTrainTooLarge = covis::regs::match::kStatusTrainTooLarge;
constexpr unsigned kMatchStatusNoTrain = covis::regs::match::kStatusNoTrain;
constexpr unsigned kMatchStatusFraming = covis::regs::match::kStatusFraming;
constexpr unsigned kMatchFlagKeepTrain = covis::regs::match::kFlagsKeepTrain;

// Distance register width: < 2^25 for 352 bytes of squared differences; all ones marks "no neighbour".
constexpr int kMatchDistBits = 26;
typedef ap_uint<kMatchDistBits> MatchDist;
// The largest distance a MatchDist holds: the distance of a neighbour slot nothing has filled yet.
constexpr uint64_t kMatchDistEmpty = (uint64_t{1} << kMatchDistBits) - 1;
typedef ap_uint<16> MatchIdx;
typedef ap_uint<25> MatchNorm;  // |v|^2 of a row of at most 352 bytes
