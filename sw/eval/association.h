#pragma once

#include <utility>
#include <vector>

#include "sw/eval/trajectory.h"

namespace covis::eval {

// Index pairs (into a, into b) of associated stamps, sorted by the stamp of a.
using Association = std::vector<std::pair<int, int>>;

// The TUM benchmark's association: every pair with |t_a - t_b| < max_difference is a candidate; candidates are
// taken greedily, smallest difference first, each stamp used at most once.
Association Associate(const Trajectory& a, const Trajectory& b, double max_difference = 0.02);

// Index of the stamp of `trajectory` closest to `stamp` (trajectory non-empty, sorted).
int ClosestIndex(const Trajectory& trajectory, double stamp);

}  // namespace covis::eval
