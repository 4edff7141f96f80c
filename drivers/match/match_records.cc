#include "drivers/match/match_records.h"

#include "drivers/device/errors.h"

namespace covis::drivers::match {

std::string RequestError(Metric metric, int dims, int k) {
  if (k < 1 || k > kMaxK) {
    // Appended rather than "literal" + std::string: GCC 12 for armhf warns (-Wrestrict) about the inlined
    // insert-at-front of that operator+ (GCC bug 105651).
    std::string text = "k must be 1..";
    text += std::to_string(kMaxK);
    text += ", got ";
    text += std::to_string(k);
    return text;
  }
  const bool hamming = metric == Metric::kHamming;
  const int max_dims = hamming ? kMaxHammingBytes : kMaxL2Dims;
  if (dims < 1 || dims > max_dims) {
    return std::to_string(dims) + "-byte descriptors are not supported for " +
           (hamming ? "Hamming (1.." : "squared L2 (1..") + std::to_string(max_dims) + " bytes)";
  }
  return "";
}

int CheckSearch(Metric metric, const ByteRows& query, const ByteRows& train, int k, const std::string& who) {
  if (query.rows < 0 || train.rows < 0) throw InputError(who + ": negative row count");
  if (query.rows > 0 && train.rows > 0 && query.dims != train.dims) {
    throw InputError(who + ": query descriptors have " + std::to_string(query.dims) + " bytes, train " +
                     std::to_string(train.dims));
  }
  const int dims = train.rows > 0 ? train.dims : query.dims;
  const bool empty = query.rows == 0 || train.rows == 0;  // nothing to ask the IP (it refuses n = 0)
  if (const std::string refused = RequestError(metric, empty ? 1 : dims, k); !refused.empty()) {
    throw InputError(who + ": " + refused);
  }
  return dims;
}

int RowWords256(Metric metric, int dims) { return metric == Metric::kHamming ? 1 : (dims + 31) / 32; }

int BeatsPerRow(Metric metric, int dims) { return 4 * RowWords256(metric, dims); }

int TileRows(Metric metric, int dims, int train_words) { return train_words / RowWords256(metric, dims); }

uint64_t MaxDistance(Metric metric, int dims) {
  return metric == Metric::kHamming ? 8ull * static_cast<uint64_t>(dims)
                                    : 255ull * 255ull * static_cast<uint64_t>(dims);
}

void PackRows(const ByteRows& rows, Metric metric, int first, int count, std::vector<uint64_t>* out) {
  const int beats = BeatsPerRow(metric, rows.dims);
  out->reserve(out->size() + static_cast<size_t>(count) * beats);
  for (int r = first; r < first + count; ++r) {
    const uint8_t* row = rows.Row(r);
    for (int w = 0; w < beats; ++w) {
      uint64_t beat = 0;
      for (int b = 0; b < 8; ++b) {
        const int j = 8 * w + b;
        if (j < rows.dims) beat |= uint64_t{row[j]} << (8 * b);
      }
      out->push_back(beat);
    }
  }
}

uint64_t PackNeighbour(const Neighbour& neighbour) {
  if (neighbour.train == kNoTrain) return kNoNeighbourBeat;
  return uint64_t{neighbour.distance} << 32 | static_cast<uint32_t>(neighbour.train);
}

Neighbour UnpackNeighbour(uint64_t beat) {
  if (beat == kNoNeighbourBeat) return Neighbour{};
  return Neighbour{static_cast<int32_t>(static_cast<uint32_t>(beat)), static_cast<uint32_t>(beat >> 32)};
}

void InsertNeighbour(Neighbour* best, int k, int32_t train, uint32_t distance) {
  if (distance >= best[k - 1].distance) return;
  int i = k - 1;
  while (i > 0 && best[i - 1].distance > distance) {
    best[i] = best[i - 1];
    --i;
  }
  best[i] = Neighbour{train, distance};
}

void MergeTile(const NeighbourLists& tile, NeighbourLists* total) {
  for (int q = 0; q < tile.queries; ++q) {
    Neighbour* best = &total->At(q, 0);
    for (int r = 0; r < tile.k; ++r) {
      const Neighbour& n = tile.At(q, r);
      if (n.train == kNoTrain) break;
      InsertNeighbour(best, total->k, n.train, n.distance);
    }
  }
}

}  // namespace covis::drivers::match
