#include "sw/slam/pose_graph_optimizer.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numeric>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "sw/core/error.h"

namespace covis::slam {

void PoseGraphOptions::Check() const {
  if (max_iterations < 1) throw InputError("pose graph: max_iterations must be >= 1");
  if (prune_rounds < 1) throw InputError("pose graph: prune_rounds must be >= 1");
  if (!(huber_chi2 > 0 && prune_chi2 > 0 && median_chi2 > 0)) throw InputError("pose graph: chi2 thresholds must be positive");
}

namespace {

// Residual sqrt(info) * LogSe3(inv(T_i) T_j inv(Z)) of one edge; node = quaternion (x, y, z, w) + translation.
class EdgeCost {
 public:
  EdgeCost(const Eigen::Isometry3d& measurement, const Matrix6d& sqrt_information)
      : q_z_(measurement.rotation()), p_z_(measurement.translation()), sqrt_info_(sqrt_information) {}

  template <typename T>
  bool operator()(const T* qi_data, const T* pi_data, const T* qj_data, const T* pj_data, T* residual) const {
    const Eigen::Map<const Eigen::Quaternion<T>> q_i(qi_data), q_j(qj_data);
    const Eigen::Map<const Eigen::Matrix<T, 3, 1>> p_i(pi_data), p_j(pj_data);
    const Eigen::Quaternion<T> q_est = q_i.conjugate() * q_j;
    const Eigen::Matrix<T, 3, 1> p_est = q_i.conjugate() * (p_j - p_i);
    // E = T_est inv(Z) = (q_est q_z^-1, p_est - q_E p_z)
    const Eigen::Quaternion<T> q_e = q_est * q_z_.conjugate().template cast<T>();
    const Eigen::Matrix<T, 3, 1> p_e = p_est - q_e * p_z_.template cast<T>();
    const T wxyz[4] = {q_e.w(), q_e.x(), q_e.y(), q_e.z()};
    Eigen::Matrix<T, 6, 1> e;
    ceres::QuaternionToAngleAxis(wxyz, e.data());
    e.template tail<3>() = p_e;
    Eigen::Map<Eigen::Matrix<T, 6, 1>> out(residual);
    out = sqrt_info_.template cast<T>() * e;
    return true;
  }

 private:
  Eigen::Quaterniond q_z_;
  Eigen::Vector3d p_z_;
  Matrix6d sqrt_info_;
};

// Upper factor U with U^T U = information, so |U e|^2 = e^T information e.
Matrix6d SqrtInformation(const Matrix6d& information) {
  const Matrix6d sym = 0.5 * (information + information.transpose());
  Eigen::LLT<Matrix6d> llt(sym);
  if (llt.info() == Eigen::Success) return llt.matrixU();
  // A rank-deficient edge (e.g. points on one line) constrains nothing along its null space: clamp it.
  Eigen::SelfAdjointEigenSolver<Matrix6d> eig(sym);
  const Eigen::Matrix<double, 6, 1> values = eig.eigenvalues().cwiseMax(0.0).cwiseSqrt();
  return values.asDiagonal() * eig.eigenvectors().transpose();
}

struct NodeBlocks {
  std::vector<std::array<double, 4>> q;
  std::vector<std::array<double, 3>> p;
};

NodeBlocks ToBlocks(const PoseGraph& g) {
  NodeBlocks b;
  for (const Eigen::Isometry3d& t : g.poses) {
    Eigen::Quaterniond q(t.rotation());
    q.normalize();
    b.q.push_back({q.x(), q.y(), q.z(), q.w()});
    b.p.push_back({t.translation().x(), t.translation().y(), t.translation().z()});
  }
  return b;
}

void FromBlocks(const NodeBlocks& b, PoseGraph* g) {
  for (size_t i = 0; i < g->poses.size(); ++i) {
    const Eigen::Quaterniond q(b.q[i][3], b.q[i][0], b.q[i][1], b.q[i][2]);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.linear() = q.normalized().toRotationMatrix();
    t.translation() = Eigen::Vector3d(b.p[i][0], b.p[i][1], b.p[i][2]);
    g->poses[i] = t;
  }
}

ceres::Solver::Summary Solve(PoseGraph* graph, const PoseGraphOptions& options, double variance_factor) {
  NodeBlocks blocks = ToBlocks(*graph);
  ceres::Problem problem;
  ceres::Manifold* quaternion = new ceres::EigenQuaternionManifold;  // owned by the problem
  const double huber = std::sqrt(options.huber_chi2 * variance_factor);
  for (const PoseGraphEdge& e : graph->edges) {
    if (e.pruned) continue;
    auto* cost = new ceres::AutoDiffCostFunction<EdgeCost, 6, 4, 3, 4, 3>(new EdgeCost(e.measurement, SqrtInformation(e.information)));
    problem.AddResidualBlock(cost, new ceres::HuberLoss(huber), blocks.q[static_cast<size_t>(e.from)].data(),
                             blocks.p[static_cast<size_t>(e.from)].data(), blocks.q[static_cast<size_t>(e.to)].data(),
                             blocks.p[static_cast<size_t>(e.to)].data());
  }
  for (size_t i = 0; i < blocks.q.size(); ++i) {
    if (!problem.HasParameterBlock(blocks.q[i].data())) continue;
    problem.SetManifold(blocks.q[i].data(), quaternion);
  }
  if (problem.HasParameterBlock(blocks.q[0].data())) {
    problem.SetParameterBlockConstant(blocks.q[0].data());
    problem.SetParameterBlockConstant(blocks.p[0].data());
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = 1;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  FromBlocks(blocks, graph);
  return summary;
}

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Prunes edges over the threshold, largest first, except a node's last edge to an earlier node.
int Prune(PoseGraph* graph, double threshold) {
  std::vector<int> links(graph->poses.size(), 0);
  for (const PoseGraphEdge& e : graph->edges) links[static_cast<size_t>(e.to)] += !e.pruned;
  std::vector<size_t> order(graph->edges.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return graph->edges[a].chi2 > graph->edges[b].chi2; });
  int pruned = 0;
  for (const size_t k : order) {
    PoseGraphEdge& e = graph->edges[k];
    if (e.pruned || e.chi2 <= threshold) continue;
    if (links[static_cast<size_t>(e.to)] <= 1) continue;
    e.pruned = true;
    --links[static_cast<size_t>(e.to)];
    ++pruned;
  }
  return pruned;
}

}  // namespace

PoseGraphReport OptimisePoseGraph(PoseGraph* graph, const PoseGraphOptions& options) {
  options.Check();
  PoseGraphReport report;
  if (graph->poses.size() < 2 || graph->edges.empty()) return report;
  for (const PoseGraphEdge& e : graph->edges) {
    if (e.from < 0 || e.to < 0 || e.from >= static_cast<int>(graph->poses.size()) || e.to >= static_cast<int>(graph->poses.size()) ||
        e.from == e.to) {
      throw InputError("pose graph: edge " + std::to_string(e.from) + " -> " + std::to_string(e.to) + " names no node pair");
    }
  }
  double factor = 1;
  for (int round = 0; round < options.prune_rounds; ++round) {
    const ceres::Solver::Summary summary = Solve(graph, options, factor);
    if (round == 0) report.initial_cost = summary.initial_cost;
    report.final_cost = summary.final_cost;
    report.iterations += static_cast<int>(summary.iterations.size());
    ++report.rounds;
    std::vector<double> chi2;
    for (PoseGraphEdge& e : graph->edges) {
      e.chi2 = EdgeChi2(*graph, e);
      if (!e.pruned && e.kind != EdgeKind::kNoMotion) chi2.push_back(e.chi2);
    }
    factor = std::max(1.0, Median(chi2) / options.median_chi2);
    if (round + 1 == options.prune_rounds) break;  // the last round only optimises
    const int pruned = Prune(graph, options.prune_chi2 * factor);
    report.pruned += pruned;
    if (pruned == 0) break;
  }
  report.variance_factor = factor;
  return report;
}

}  // namespace covis::slam
