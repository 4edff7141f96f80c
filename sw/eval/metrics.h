#pragma once

#include <vector>

#include "sw/eval/alignment.h"
#include "sw/eval/association.h"
#include "sw/eval/trajectory.h"

namespace covis::eval {

struct ErrorStats {
  int count = 0;
  double rmse = 0, mean = 0, median = 0, max = 0;
};
ErrorStats Stats(std::vector<double> values);

struct AteResult {
  int pairs = 0;
  Similarity alignment;
  ErrorStats translation;          // metres (reference unit)
  std::vector<double> errors;      // per associated pair, in association order
  Association association;         // (estimate index, reference index)
};

struct AteOptions {
  AlignmentKind align = AlignmentKind::kSe3;
  double max_time_difference = 0.02;
  void Check() const;
};

// Absolute trajectory error as the TUM benchmark defines it (see ../shared/data/README.md). Throws InputError if
// fewer than 3 stamps associate.
AteResult ComputeAte(const Trajectory& estimate, const Trajectory& reference, const AteOptions& options = {});

struct RpeOptions {
  double delta = 1.0;  // seconds between the two poses of a pair
  // Scale applied to the estimated relative translation (1 for metric estimates; for monocular pass the Sim(3)
  // scale of ComputeAte).
  double scale = 1.0;
  void Check() const;
};

struct RpeResult {
  int pairs = 0;
  ErrorStats translation;  // metres
  ErrorStats rotation;     // degrees
};

// Relative pose error with a fixed time delta, the TUM benchmark's definition: pair (i, j = closest estimated
// stamp to t_i + delta, j not the last), ground truth by closest stamp, skipped when further than twice the
// median ground-truth spacing; error = inv(inv(E_i) E_j) inv(G_i) G_j.
RpeResult ComputeRpe(const Trajectory& estimate, const Trajectory& reference, const RpeOptions& options = {});

}  // namespace covis::eval
