#include "hls/match/match_csim.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "hls/match/match_accel.h"
#include "sw/core/error.h"

namespace covis::match::hw {

CsimRaw RunMatchCsimRaw(uint32_t n_train, uint32_t n_query, uint32_t k, uint32_t metric, uint32_t dims,
                        uint32_t train_base, uint32_t flags, const std::vector<uint64_t>& src) {
  hls::stream<MatchBeat> in("src"), out("knn");
  for (size_t i = 0; i < src.size(); ++i) {
    MatchBeat beat;
    beat.data = src[i];
    beat.last = i + 1 == src.size() ? 1 : 0;
    in.write(beat);
  }
  ap_uint<32> status = 0, cycles = 0;
  match_accel(in, out, n_train, n_query, k, metric, dims, train_base, flags, status, cycles);
  CsimRaw raw;
  raw.status = static_cast<uint32_t>(status);
  raw.cycles = static_cast<uint32_t>(cycles);
  raw.left_in_src = in.size();
  while (!out.empty()) {
    const MatchBeat beat = out.read();
    raw.out.push_back(beat.data.to_uint64());
    raw.out_last.push_back(beat.last != 0);
    raw.out_user.push_back(beat.user != 0);
  }
  return raw;
}

CsimRun RunMatchCsim(Metric metric, const DescriptorView& query, const DescriptorView& train, int k,
                     int max_tile_rows) {
  if (k < 1 || k > kMaxK) throw InputError("match C-sim: k must be 1.." + std::to_string(kMaxK) + ", got " + std::to_string(k));
  if (query.rows > 0 && train.rows > 0 && query.dims != train.dims) {
    throw InputError("match C-sim: query descriptors have " + std::to_string(query.dims) + " bytes, train " +
                     std::to_string(train.dims));
  }
  const int dims = train.rows > 0 ? train.dims : query.dims;
  const int max_dims = metric == Metric::kHamming ? kHammingMaxBytes : kMaxL2Dims;
  if (query.rows > 0 && (dims < 1 || dims > max_dims)) {
    throw InputError("match C-sim: " + std::to_string(dims) + "-byte descriptors; the kernel takes 1.." +
                     std::to_string(max_dims) + " for this metric");
  }
  CsimRun run;
  run.result = KnnResult(k, query.rows);
  if (query.rows == 0 || train.rows == 0) return run;

  int tile_rows = TileRows(metric, dims, kMatchTrainWords);
  if (max_tile_rows > 0) tile_rows = std::min(tile_rows, max_tile_rows);
  const uint32_t metric_reg = metric == Metric::kHamming ? kMetricHamming : kMetricSquaredL2;
  std::vector<uint64_t> src;
  for (int first = 0, tile = 0; first < train.rows; first += tile_rows, ++tile) {
    const int n = std::min(tile_rows, train.rows - first);
    src.clear();
    PackRows(train, metric, first, n, &src);
    PackRows(query, metric, 0, query.rows, &src);
    const CsimRaw raw = RunMatchCsimRaw(static_cast<uint32_t>(n), static_cast<uint32_t>(query.rows),
                                        static_cast<uint32_t>(k), metric_reg, static_cast<uint32_t>(dims),
                                        static_cast<uint32_t>(first), 0, src);
    if (raw.status != 0) throw std::runtime_error("match C-sim: status " + std::to_string(raw.status));
    if (raw.out.size() != static_cast<size_t>(query.rows) * k || raw.left_in_src != 0) {
      throw std::runtime_error("match C-sim: " + std::to_string(raw.out.size()) + " result beats, " +
                               std::to_string(raw.left_in_src) + " input beats left");
    }
    KnnResult part(k, query.rows);
    for (size_t i = 0; i < raw.out.size(); ++i) part.entries[i] = UnpackResult(raw.out[i]);
    if (tile == 0) run.result = part;
    else MergeTile(part, &run.result);
    ++run.runs;
    run.iterations += raw.cycles;
  }
  return run;
}

}  // namespace covis::match::hw
