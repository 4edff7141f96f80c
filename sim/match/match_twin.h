#pragma once
// The Verilator twin of match_accel (hw/ip/match): the RTL driven only through its ports, AXI4-Lite for control,
// the `src` and `knn` AXI4-Streams for data, with seeded random TVALID gaps and TREADY back-pressure. Every wait is
// bounded in cycles; a hung or misbehaving core is a covis::DeviceError. It speaks the IP's records
// (drivers/match/match_records.h), as the driver does.

#include <cstdint>
#include <memory>
#include <vector>

#include "drivers/match/match_records.h"

namespace covis::sim {

struct MatchTwinOptions {
  uint64_t seed = 1;                  // stream-gap / back-pressure pattern
  double src_gap_probability = 0.0;   // chance that the host leaves TVALID low in a cycle, [0, 0.95]
  double knn_stall_probability = 0.0; // chance that the host holds TREADY low in a cycle, [0, 0.95]
  int max_tile_rows = 0;              // > 0: never put more train rows than this on chip at once (tests tiling)
  double clock_hz = 150e6;            // only converts cycles to fabric time
  uint64_t timeout_cycles = 0;        // per run; 0 = 16x the cycle model plus slack

  void Check() const;  // InputError naming the field
};

struct MatchTwinStats {
  uint64_t cycles = 0;       // every clock the host spent, register accesses and tiles included
  uint64_t core_cycles = 0;  // sum of the CYCLES register (start to done) over the runs
  int runs = 0;              // accelerator runs (train tiles)
  double FabricSeconds(double clock_hz) const { return static_cast<double>(cycles) / clock_hz; }
};

struct MatchTwinRun {
  drivers::match::NeighbourLists result;
  MatchTwinStats stats;
};

// Build parameters of the verilated instance, read from its registers.
struct MatchTwinInfo {
  uint32_t id = 0, version = 0, lanes = 0, train_words = 0, l2_lanes = 0;  // lanes = Hamming lanes
};

// One verilated match_accel. Not thread-safe; one instance per thread.
class MatchTwin {
 public:
  explicit MatchTwin(const MatchTwinOptions& options = {});
  ~MatchTwin();
  MatchTwin(const MatchTwin&) = delete;
  MatchTwin& operator=(const MatchTwin&) = delete;

  const MatchTwinInfo& info() const;

  // Exact k-NN of `query` against `train` on the twin: tiles the train set to the on-chip capacity, merges the
  // partial results. Throws InputError for parameters the IP does not take (checked before touching it) and
  // DeviceError when the IP reports an error, times out or answers a bus error.
  MatchTwinRun Run(drivers::match::Metric metric, const drivers::match::ByteRows& query,
                   const drivers::match::ByteRows& train, int k);

  // One raw accelerator run with register values as given (for the error-path tests): streams `src` beats (the
  // last with TLAST), collects `knn` beats, returns the STATUS register. Throws DeviceError on timeout.
  struct RawRun {
    uint32_t status = 0;
    uint32_t core_cycles = 0;
    std::vector<uint64_t> out;
    size_t consumed = 0;  // src beats the IP accepted
  };
  RawRun RunRaw(uint32_t n_train, uint32_t n_query, uint32_t k, uint32_t metric, uint32_t dims, uint32_t train_base,
                uint32_t flags, const std::vector<uint64_t>& src, uint64_t timeout_cycles);

  uint64_t cycles() const;
  uint32_t ReadRegister(uint32_t offset);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// One-shot form: a fresh twin, one Run.
MatchTwinRun RunMatchTwin(drivers::match::Metric metric, const drivers::match::ByteRows& query,
                          const drivers::match::ByteRows& train, int k, const MatchTwinOptions& options = {});

}  // namespace covis::sim
