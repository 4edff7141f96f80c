#pragma once

#include <string>

#include "sw/slam/pose_graph.h"

namespace covis::slam {

struct PoseGraphOptions {
  int max_iterations = 100;  // Levenberg-Marquardt iterations per round
  // Optimisation rounds, each but the last followed by pruning; stops early when a round prunes nothing.
  int prune_rounds = 4;
  // Thresholds on an edge's chi2 (6 degrees of freedom): the Huber loss turns linear beyond the 95 % quantile
  // (12.59) and an edge beyond the 99.9 % quantile (22.46) after optimisation is pruned. Both scale with the graph's
  // variance factor (median chi2 / 5.35, the chi2_6 median; at least 1): the edges' information comes from point
  // noise models that do not see every error source (calibration, synchronisation), so the graph measures how much
  // larger its residuals are and judges each edge against the others.
  double huber_chi2 = 12.59;
  double prune_chi2 = 22.46;
  double median_chi2 = 5.348;
  void Check() const;
};

struct PoseGraphReport {
  int rounds = 0;
  int iterations = 0;      // solver iterations over all rounds
  int pruned = 0;
  double variance_factor = 1;
  double initial_cost = 0, final_cost = 0;  // of the first and the last round (Ceres cost, robustified)
};

// Optimises the poses (node 0 fixed) over the edges not yet pruned with Ceres (quaternion + translation per node,
// sparse normal Cholesky), then prunes edges with large residuals and optimises again. A node's last edge to an
// earlier node is never pruned, so every node stays attached to the first.
PoseGraphReport OptimisePoseGraph(PoseGraph* graph, const PoseGraphOptions& options);

}  // namespace covis::slam
