#pragma once

// The engine interface of covis::Matcher: the exact integer k-NN it runs for every search but FLANN's. One engine
// per Matcher, for its lifetime; KnnEngine::Create picks it.

#include <memory>
#include <string>

#include "sw/core/accel_stats.h"
#include "sw/match/knn_types.h"

namespace covis::accel {
class Accelerator;
}  // namespace covis::accel

namespace covis::match {

struct MatcherOptions;

class KnnEngine {
 public:
  // The engine for `options`: with options.accel.backend off the exact software engine (bf, options.bf), otherwise
  // the matcher accelerator on `accelerator` (one made from options.accel when it is empty) with that software
  // engine answering whenever the fabric does not (match_accel_engine.h). InputError for invalid options.
  static std::unique_ptr<KnnEngine> Create(const MatcherOptions& options,
                                           std::shared_ptr<accel::Accelerator> accelerator = {});

  virtual ~KnnEngine() = default;

  // Short name for logs and benchmark tables ("bf", "sim", "board").
  virtual std::string Name() const = 0;

  // Takes the train set. The view is only valid during the call: an engine keeps its own copy (or its on-chip
  // image of it). Throws covis::InputError for unsupported sizes.
  virtual void SetTrain(Metric metric, const DescriptorView& train) = 0;

  // Exact k-NN of every query row against the train set, with the tie rule and "no neighbour" slots of
  // KnnResult. Must equal GoldenKnn() bit for bit. Throws covis::InputError for a k or size the engine refuses.
  virtual KnnResult Search(const DescriptorView& query, int k) = 0;

  // What the last Search cost. Software engines report no fabric cycles; the accelerated one reports the twin's
  // clocks so a pipeline holding only a Matcher can print fabric time beside host CPU time.
  virtual AccelRunStats LastRunStats() const { return AccelRunStats{}; }
};

}  // namespace covis::match
