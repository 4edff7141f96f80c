#include "sim/match/match_csim.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "drivers/device/errors.h"
#include "hls/match/match_accel.h"

namespace covis::sim {

namespace records = drivers::match;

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
    if (beat.keep != 0xFFu || beat.strb != 0xFFu) {
      throw std::logic_error("match_accel C-sim: a result beat with TKEEP/TSTRB not all ones (the RTL drives all ones)");
    }
    raw.out.push_back(beat.data.to_uint64());
    raw.out_last.push_back(beat.last != 0);
    raw.out_user.push_back(beat.user != 0);
  }
  return raw;
}

CsimRun RunMatchCsim(records::Metric metric, const records::ByteRows& query, const records::ByteRows& train, int k,
                     int max_tile_rows) {
  const int dims = records::CheckSearch(metric, query, train, k, "match C-sim");
  CsimRun run;
  run.result = records::NeighbourLists(k, query.rows);
  if (query.rows == 0 || train.rows == 0) return run;

  int tile_rows = records::TileRows(metric, dims, kMatchTrainWords);
  if (max_tile_rows > 0) tile_rows = std::min(tile_rows, max_tile_rows);
  std::vector<uint64_t> src;
  for (int first = 0, tile = 0; first < train.rows; first += tile_rows, ++tile) {
    const int n = std::min(tile_rows, train.rows - first);
    src.clear();
    records::PackRows(train, metric, first, n, &src);
    records::PackRows(query, metric, 0, query.rows, &src);
    const CsimRaw raw = RunMatchCsimRaw(static_cast<uint32_t>(n), static_cast<uint32_t>(query.rows),
                                        static_cast<uint32_t>(k), static_cast<uint32_t>(metric),
                                        static_cast<uint32_t>(dims), static_cast<uint32_t>(first), 0, src);
    if (raw.status != 0) throw std::runtime_error("match C-sim: status " + std::to_string(raw.status));
    if (raw.out.size() != static_cast<size_t>(query.rows) * k || raw.left_in_src != 0) {
      throw std::runtime_error("match C-sim: " + std::to_string(raw.out.size()) + " result beats, " +
                               std::to_string(raw.left_in_src) + " input beats left");
    }
    records::NeighbourLists part(k, query.rows);
    for (size_t i = 0; i < raw.out.size(); ++i) part.entries[i] = records::UnpackNeighbour(raw.out[i]);
    if (tile == 0) run.result = part;
    else records::MergeTile(part, &run.result);
    ++run.runs;
    run.iterations += raw.cycles;
  }
  return run;
}

}  // namespace covis::sim
