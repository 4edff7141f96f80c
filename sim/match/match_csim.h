#pragma once
// The HLS kernel match_accel (hls/match) run as native C-simulation, fed and read with the IP's records
// (drivers/match/match_records.h), as the driver and the twin feed the RTL.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "drivers/match/match_records.h"

namespace covis::sim {

// The kernel over the whole train set: tiles of at most the on-chip capacity (or `max_tile_rows` when > 0), each
// one call of match_accel(), the tiles' lists merged in train order. Throws covis::InputError for parameters the
// kernel refuses (k, dims, mismatched sizes), std::runtime_error when the kernel reports a status bit or emits a
// malformed result stream.
struct CsimRun {
  drivers::match::NeighbourLists result;
  int runs = 0;             // kernel calls (tiles)
  uint64_t iterations = 0;  // sum of the kernel's `cycles` output (pipeline iterations at II = 1)
};
CsimRun RunMatchCsim(drivers::match::Metric metric, const drivers::match::ByteRows& query,
                     const drivers::match::ByteRows& train, int k, int max_tile_rows = 0);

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

}  // namespace covis::sim
