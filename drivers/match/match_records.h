#pragma once
// The records of match_accel (hw/ip/match): descriptor rows in, neighbour records out. The one codec every host of
// the IP shares: its driver (match_driver.h), the twin harness and the HLS C-simulation wrapper (sim/match), and,
// through the driver, covis::Matcher's accelerated engine. Plain C++ and the generated register constants.
//
// Input stream `src` (64-bit beats): n_train train rows (none with flags.keep_train), then n_query query rows. A
// row is BeatsPerRow() beats = whole 256-bit words (Hamming 1, squared L2 ceil(dims/32)); byte j of the row sits in
// bits [8*(j%8)+7 : 8*(j%8)] of beat j/8; bytes past `dims` are zero. TLAST is set on the last query beat only.
// Output stream `knn`: for each query in order, k beats {distance (bits 63..32), train index (bits 31..0)}; a slot
// without neighbour is all ones (index -1, distance 0xFFFFFFFF). TUSER marks rank 0, TLAST the last beat.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "regs/match_regs.h"

namespace covis::drivers::match {

// The METRIC register's values.
enum class Metric : uint32_t { kHamming = 0, kSquaredL2 = 1 };

inline constexpr int kMaxK = static_cast<int>(regs::match::kMaxK);
inline constexpr int kMaxHammingBytes = static_cast<int>(regs::match::kMaxHammingBytes);
inline constexpr int kMaxL2Dims = static_cast<int>(regs::match::kMaxL2Dims);
// The train index and distance of a slot without neighbour (fewer train rows than k).
inline constexpr int32_t kNoTrain = -1;
inline constexpr uint32_t kNoDistance = 0xFFFF'FFFFu;
inline constexpr uint64_t kNoNeighbourBeat =
    uint64_t{regs::match::kNoNeighbourBeat} << 32 | uint64_t{regs::match::kNoNeighbourBeat};

// `rows` descriptors of `dims` bytes, row r at data + r * stride.
struct ByteRows {
  const uint8_t* data = nullptr;
  int rows = 0;
  int dims = 0;
  size_t stride = 0;

  const uint8_t* Row(int r) const { return data + static_cast<size_t>(r) * stride; }
};

struct Neighbour {
  int32_t train = kNoTrain;
  uint32_t distance = kNoDistance;

  friend bool operator==(const Neighbour& a, const Neighbour& b) {
    return a.train == b.train && a.distance == b.distance;
  }
};

// k slots per query, query-major, each query's in rank order: ascending distance, equal distances by ascending train
// index (cv::BFMatcher's order).
struct NeighbourLists {
  int k = 0;
  int queries = 0;
  std::vector<Neighbour> entries;

  NeighbourLists() = default;
  NeighbourLists(int k_, int queries_) : k(k_), queries(queries_), entries(static_cast<size_t>(k_) * queries_) {}

  Neighbour& At(int query, int rank) { return entries[static_cast<size_t>(query) * k + rank]; }
  const Neighbour& At(int query, int rank) const { return entries[static_cast<size_t>(query) * k + rank]; }

  friend bool operator==(const NeighbourLists& a, const NeighbourLists& b) {
    return a.k == b.k && a.queries == b.queries && a.entries == b.entries;
  }
};

// What the IP refuses about a request ("k must be 1..4, got 5"), empty when it takes it: Hamming on 1..32 bytes,
// squared L2 on 1..352, k 1..4.
std::string RequestError(Metric metric, int dims, int k);

// The checks every runner of the IP (driver, twin harness, C-simulation) makes of one search before it packs a beat:
// row counts not negative, query and train of one size when both have rows, and RequestError — of k always, of the
// size only when there is something to search. InputError starting with `who` ("matcher accelerator: ...")
// otherwise. Returns the descriptor size in bytes.
int CheckSearch(Metric metric, const ByteRows& query, const ByteRows& train, int k, const std::string& who);

// 256-bit words per row in the train memory (and per query in an L2 lane's store): the L2 lanes take 32 bytes per
// clock, so rows are padded to whole words.
int RowWords256(Metric metric, int dims);
// 64-bit stream beats per row.
int BeatsPerRow(Metric metric, int dims);
// Rows a train memory of `train_words` 256-bit words holds for this metric and size.
int TileRows(Metric metric, int dims, int train_words);
// The largest distance a real neighbour can have: a result beat above it is corrupt.
uint64_t MaxDistance(Metric metric, int dims);

// Appends rows [first, first + count) of `rows` as beats.
void PackRows(const ByteRows& rows, Metric metric, int first, int count, std::vector<uint64_t>* out);

uint64_t PackNeighbour(const Neighbour& neighbour);
Neighbour UnpackNeighbour(uint64_t beat);

// Inserts a candidate into the sorted list best[0..k-1] as cv::BFMatcher does: it enters only when strictly
// closer than the k-th and goes behind every equal distance, so candidates offered in ascending train order keep
// ties in train order.
void InsertNeighbour(Neighbour* best, int k, int32_t train, uint32_t distance);

// Merges the lists of one train tile into `total` (same k and queries). Tiles must come in ascending train order:
// the tie rule above then orders the merged lists exactly as one search over the whole train set would.
void MergeTile(const NeighbourLists& tile, NeighbourLists* total);

}  // namespace covis::drivers::match
