#pragma once
// What one accelerated call cost, in a form every kernel shares, so pipelines can print fabric time beside host
// CPU time without knowing which kernel or backend ran. Cycles come only from the twin (the board reports none:
// its fabric time would have to be measured with a PL timer, which the IPs' CYCLES registers provide per run).

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace covis {

struct AccelRunStats {
  // "board", "sim" or "software": which backend produced the last result.
  std::string backend = "software";
  // Fabric clocks from the first register access of the call to the last one, transfers included (twin only).
  uint64_t fabric_cycles = 0;
  // The clock those cycles are counted at (the twin's configured FCLK); 0 when no cycles were counted.
  double clock_hz = 0.0;
  // Optional breakdown, in call order, e.g. {"level0.stream", 308123}, {"level0.describe", 41234}. Phases may
  // overlap in time (two IPs running at once), so they need not sum to fabric_cycles.
  std::vector<std::pair<std::string, uint64_t>> phases;

  bool ran_on_fabric() const { return backend == "board" || backend == "sim"; }
  double fabric_seconds() const { return clock_hz > 0.0 ? static_cast<double>(fabric_cycles) / clock_hz : 0.0; }
};

}  // namespace covis
