#pragma once

// The backend interface of covis::Matcher. Header-only on purpose: the Verilator twin (sim/match) and the board
// driver (drivers/match) implement it without linking covis_match.

#include <memory>
#include <string>

#include "sw/core/accel_stats.h"
#include "sw/match/knn_types.h"

namespace covis::match {

class KnnEngine {
 public:
  virtual ~KnnEngine() = default;

  // Short name for logs and benchmark tables ("bf", "sim", "board").
  virtual std::string Name() const = 0;

  // Whether this engine can search descriptors of this metric and size for this k. The matcher checks it before
  // SetTrain so that "auto" can pick another engine instead of failing half-way.
  virtual bool Supports(Metric metric, int dims, int k) const = 0;

  // Takes the train set. The view is only valid during the call: an engine keeps its own copy (or its on-chip
  // image of it). Throws covis::InputError for unsupported sizes, covis::DeviceError for hardware faults.
  virtual void SetTrain(Metric metric, const DescriptorView& train) = 0;

  // Exact k-NN of every query row against the train set, with the tie rule and "no neighbour" slots of
  // KnnResult. Must equal GoldenKnn() bit for bit.
  virtual KnnResult Search(const DescriptorView& query, int k) = 0;

  // What the last Search cost. Software engines report no fabric cycles; the twin and the board override it so a
  // pipeline holding only a Matcher can print fabric time beside host CPU time.
  virtual AccelRunStats LastRunStats() const { return AccelRunStats{}; }
};

}  // namespace covis::match
