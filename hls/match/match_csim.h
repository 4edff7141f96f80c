#pragma once
// Host side of match_accel: the stream format shared by the HLS source, the RTL and every host that feeds them
// (this C-simulation wrapper, the Verilator twin, the board driver), tiling and merging, and RunMatchCsim. The
// inline part is plain C++ (no HLS types, no covis libraries) so the twin and the driver include it alone.
//
// Input stream `src` (64-bit beats): n_train train rows (skipped with keep_train), then n_query query rows. A row
// is WordsPerRow() beats = whole 256-bit words (Hamming 1, L2 ceil(dims/32)); byte j of the row sits in bits
// [8*(j%8)+7 : 8*(j%8)] of beat j/8; bytes past `dims` are zero. TLAST is set on the last query beat only.
// Output stream `knn`: for each query in order, k beats {distance (bits 63..32), train index (bits 31..0)};
// a slot without neighbour is all ones (index -1, distance 0xFFFFFFFF). TUSER marks rank 0, TLAST the last beat.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "regs/match_consts.h"
#include "sw/match/knn_types.h"

namespace covis::match::hw {

inline constexpr uint32_t kMetricHamming = ::covis::regs::match::kMetricHamming;
inline constexpr uint32_t kMetricSquaredL2 = ::covis::regs::match::kMetricSquaredL2;
inline constexpr int kHammingMaxBytes = ::covis::regs::match::kMaxHammingBytes;
inline constexpr int kHammingWords = 4;
// Both words of the beat carry the register description's no-neighbour word.
inline constexpr uint64_t kNoNeighbourBeat =
    (uint64_t{::covis::regs::match::kNoNeighbourBeat} << 32) | ::covis::regs::match::kNoNeighbourBeat;

// 256-bit words per row in the train memory (and per query in an L2 lane's store): the L2 lanes take 32 bytes per
// clock, so rows are padded to whole words.
inline int RowWords256(Metric metric, int dims) { return metric == Metric::kHamming ? 1 : (dims + 31) / 32; }

// 64-bit stream beats per row.
inline int WordsPerRow(Metric metric, int dims) { return 4 * RowWords256(metric, dims); }

// Rows a train memory of `train_words` 256-bit words holds for this metric and size.
inline int TileRows(Metric metric, int dims, int train_words) { return train_words / RowWords256(metric, dims); }

// Appends rows [first, first + count) of `view` as beats.
inline void PackRows(const DescriptorView& view, Metric metric, int first, int count, std::vector<uint64_t>* out) {
  const int words = WordsPerRow(metric, view.dims);
  for (int r = first; r < first + count; ++r) {
    const uint8_t* row = view.Row(r);
    for (int w = 0; w < words; ++w) {
      uint64_t beat = 0;
      for (int b = 0; b < 8; ++b) {
        const int j = 8 * w + b;
        if (j < view.dims) beat |= uint64_t{row[j]} << (8 * b);
      }
      out->push_back(beat);
    }
  }
}

inline uint64_t PackResult(const KnnEntry& e) {
  if (e.train == kNoNeighbour) return kNoNeighbourBeat;
  return (uint64_t{e.distance} << 32) | static_cast<uint32_t>(e.train);
}

inline KnnEntry UnpackResult(uint64_t beat) {
  if (beat == kNoNeighbourBeat) return KnnEntry{};
  return KnnEntry{static_cast<int32_t>(static_cast<uint32_t>(beat)), static_cast<uint32_t>(beat >> 32)};
}

// Merges the partial result of one train tile into `total` (both query-major with the same k). Tiles must be
// merged in ascending train order: KnnInsert puts a candidate behind equal distances, so ties stay ordered by
// train index exactly as one search over the whole set would order them.
inline void MergeTile(const KnnResult& tile, KnnResult* total) {
  for (int q = 0; q < tile.queries; ++q) {
    KnnEntry* best = &total->At(q, 0);
    for (int r = 0; r < tile.k; ++r) {
      const KnnEntry& e = tile.At(q, r);
      if (e.train == kNoNeighbour) break;
      KnnInsert(best, total->k, e.train, e.distance);
    }
  }
}

// The HLS kernel run as C-simulation over the whole train set: tiles of at most the on-chip capacity (or
// `max_tile_rows` when > 0), each one call of match_accel(), partial results merged with MergeTile. Throws
// covis::InputError for parameters the kernel refuses (k, dims, mismatched sizes), std::runtime_error when the
// kernel reports a status bit or emits a malformed result stream.
struct CsimRun {
  KnnResult result;
  int runs = 0;             // kernel calls (tiles)
  uint64_t iterations = 0;  // sum of the kernel's `cycles` output (pipeline iterations at II = 1)
};
CsimRun RunMatchCsim(Metric metric, const DescriptorView& query, const DescriptorView& train, int k,
                     int max_tile_rows = 0);

// One raw kernel call (error-path tests): returns the status output and the result beats.
struct CsimRaw {
  uint32_t status = 0;
  uint32_t cycles = 0;
  std::vector<uint64_t> out;
  std::vector<bool> out_last, out_user;
  size_t left_in_src = 0;  // beats the kernel did not read
};
CsimRaw RunMatchCsimRaw(uint32_t n_train, uint32_t n_query, uint32_t k, uint32_t metric, uint32_t dims,
                        uint32_t train_base, uint32_t flags, const std::vector<uint64_t>& src);

}  // namespace covis::match::hw
