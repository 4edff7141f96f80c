// The matcher IP's records (drivers/match/match_records.h) as the host packs and decodes them: the request checks
// (CheckSearch, RequestError), descriptor rows packed into beats, neighbour beats unpacked, and the merge of tile
// lists the driver does with them (InsertNeighbour, MergeTile). Input: metric, dims, k, the row split, then bytes
// that are the rows and afterwards the result beats of two tiles.
#include <cstring>
#include <vector>

#include "drivers/device/errors.h"
#include "drivers/match/match_records.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;
using namespace covis::drivers::match;

namespace {

// Rank order of one query's list: ascending distance, real neighbours before empty slots.
void ExpectRanked(const NeighbourLists& lists) {
  for (int q = 0; q < lists.queries; ++q) {
    for (int r = 1; r < lists.k; ++r) {
      const Neighbour &a = lists.At(q, r - 1), &b = lists.At(q, r);
      Expect(a.distance <= b.distance, "a merged list is sorted by distance");
      Expect(a.train != kNoTrain || b.train == kNoTrain, "empty slots come last");
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 5) return 0;
  const Metric metric = (data[0] & 1) ? Metric::kSquaredL2 : Metric::kHamming;
  const int dims = (data[1] | (data[2] & 1) << 8) - 16;  // -16..495: below, inside and beyond both metrics' sizes
  const int k = static_cast<int>(data[3] % 8) - 1;      // -1..6
  const int split = data[4];
  data += 5;
  size -= 5;

  const int row_bytes = dims > 0 ? dims : 1;
  const int rows = static_cast<int>(std::min<size_t>(size / row_bytes, 64));
  const int query_rows = std::min(rows, split % 65);
  const ByteRows query{data, query_rows, dims, static_cast<size_t>(row_bytes)};
  const ByteRows train{data + static_cast<size_t>(query_rows) * row_bytes, rows - query_rows, dims,
                       static_cast<size_t>(row_bytes)};
  int checked_dims = 0;
  try {
    checked_dims = CheckSearch(metric, query, train, k, "matcher accelerator");
  } catch (const covis::InputError&) {
    return 0;
  }
  Expect(k >= 1 && k <= kMaxK, "a search that passes has k in 1..kMaxK");
  if (query.rows == 0 || train.rows == 0) return 0;
  Expect(RequestError(metric, checked_dims, k).empty(), "a checked size is one the IP takes");

  std::vector<uint64_t> beats;
  PackRows(train, metric, 0, train.rows, &beats);
  PackRows(query, metric, 0, query.rows, &beats);
  Expect(beats.size() == static_cast<size_t>(rows) * BeatsPerRow(metric, dims), "beats per row");
  for (int r = 0; r < rows; ++r) {
    const ByteRows& from = r < train.rows ? train : query;
    const uint8_t* row = from.Row(r < train.rows ? r : r - train.rows);
    const uint64_t* packed = beats.data() + static_cast<size_t>(r) * BeatsPerRow(metric, dims);
    for (int j = 0; j < dims; ++j) {
      Expect(static_cast<uint8_t>(packed[j / 8] >> (8 * (j % 8))) == row[j], "byte j of a row in beat j/8");
    }
  }

  // The result beats of two tiles, checked as the driver checks them, merged as the driver merges them.
  const size_t used = static_cast<size_t>(rows) * row_bytes;
  const size_t tile_beats = static_cast<size_t>(query.rows) * k;
  if (size - used < 2 * tile_beats * 8) return 0;
  NeighbourLists total(k, query.rows);
  const uint64_t max_distance = MaxDistance(metric, dims);
  for (int tile = 0; tile < 2; ++tile) {
    NeighbourLists lists(k, query.rows);
    for (size_t i = 0; i < tile_beats; ++i) {
      uint64_t beat;
      std::memcpy(&beat, data + used + (tile * tile_beats + i) * 8, 8);
      const Neighbour n = UnpackNeighbour(beat);
      // The driver's checks: an empty slot is all ones, a neighbour a real index within the distance bound.
      if (n.train == kNoTrain ? beat != kNoNeighbourBeat : (n.train < 0 || n.distance > max_distance)) return 0;
      Expect(PackNeighbour(n) == beat, "neighbour beats the driver accepts round-trip");
      lists.entries[i] = n;
    }
    MergeTile(lists, &total);
    ExpectRanked(total);
  }
  return 0;
}
