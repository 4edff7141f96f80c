#pragma once
// What the demo's per-frame cosimulation checked, and the error it raises when the hardware and the golden
// software disagree. Deliberately not a DeviceError: callers with a software fallback catch DeviceError and carry
// on in software, and a wrong hardware result must stop the run instead of being papered over.

#include <cstdint>
#include <stdexcept>

namespace covis::pipeline {

class CosimMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Running totals of one checked kernel over a run.
struct CosimTotals {
  int calls = 0;              // accelerated calls whose result was compared
  uint64_t items = 0;         // compared elements: corners / keypoints+descriptors, or k-NN entries
  uint64_t fabric_cycles = 0; // sum of the calls' twin cycles
  double clock_hz = 0;        // the twin's clock (0 = no cycles counted)
  double fabric_seconds() const { return clock_hz > 0 ? static_cast<double>(fabric_cycles) / clock_hz : 0.0; }
};

}  // namespace covis::pipeline
