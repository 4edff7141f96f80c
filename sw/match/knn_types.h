#pragma once

// Plain data of the golden model, the software engines and covis::Matcher: no OpenCV and no covis library
// needed. The IP's own records (drivers/match/match_records.h) mirror them; the accelerated engine converts.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace covis::match {

// Largest k the golden model, the engines and covis::Matcher support: the matcher IP's (regs/match_regs.h kMaxK,
// which sw/match/match_accel_engine.cc holds it equal to).
inline constexpr int kMaxK = 4;
// Train index of a k-NN slot that has no neighbour (the train set has fewer than k rows).
inline constexpr int32_t kNoNeighbour = -1;
// Distance stored in a slot without neighbour; larger than any real distance of either metric.
inline constexpr uint32_t kNoDistance = 0xFFFFFFFFu;

// Hamming: popcount(q XOR t) over `dims` bytes (ORB: 32 bytes = 256 bits).
// SquaredL2U8: sum over `dims` of (q_i - t_i)^2 with q_i, t_i in 0..255 (quantised float descriptors, see
// quantize.h); at most kMaxL2Dims dims, so a distance is < 2^25 and fits a uint32 exactly.
enum class Metric : uint8_t { kHamming = 0, kSquaredL2U8 = 1 };

inline constexpr int kMaxHammingBytes = 64;  // BRISK / AKAZE size; the fabric engine takes 32 only
inline constexpr int kMaxL2Dims = 352;       // SHOT352

// A read-only view of row-major descriptors: `rows` descriptors of `dims` bytes each, row r at data + r * stride.
struct DescriptorView {
  const uint8_t* data = nullptr;
  int rows = 0;
  int dims = 0;
  size_t stride = 0;

  const uint8_t* Row(int r) const { return data + static_cast<size_t>(r) * stride; }
};

struct KnnEntry {
  int32_t train = kNoNeighbour;
  uint32_t distance = kNoDistance;

  friend bool operator==(const KnnEntry& a, const KnnEntry& b) {
    return a.train == b.train && a.distance == b.distance;
  }
};

// The compact k-NN result the hardware is compared against: for every query, k slots in rank order
// (ascending distance, equal distances by ascending train index). When the train set has n < k rows, slots
// n..k-1 hold {kNoNeighbour, kNoDistance}.
struct KnnResult {
  int k = 0;
  int queries = 0;
  std::vector<KnnEntry> entries;  // queries * k, query-major

  KnnResult() = default;
  KnnResult(int k_, int queries_) : k(k_), queries(queries_), entries(static_cast<size_t>(k_) * queries_) {}

  KnnEntry& At(int query, int rank) { return entries[static_cast<size_t>(query) * k + rank]; }
  const KnnEntry& At(int query, int rank) const { return entries[static_cast<size_t>(query) * k + rank]; }

  friend bool operator==(const KnnResult& a, const KnnResult& b) {
    return a.k == b.k && a.queries == b.queries && a.entries == b.entries;
  }
};

// Inserts candidate (train, distance) into the sorted list best[0..k-1] exactly as cv::BFMatcher does:
// a candidate enters only if strictly closer than the current k-th, and goes behind every equal distance. Since
// train indices arrive in ascending order, ties end up ordered by ascending train index. The hosts of the IP merge
// their tiles with the same rule (drivers/match/match_records.h InsertNeighbour).
inline void KnnInsert(KnnEntry* best, int k, int32_t train, uint32_t distance) {
  if (distance >= best[k - 1].distance) return;
  int i = k - 1;
  while (i > 0 && best[i - 1].distance > distance) {
    best[i] = best[i - 1];
    --i;
  }
  best[i] = KnnEntry{train, distance};
}

}  // namespace covis::match
