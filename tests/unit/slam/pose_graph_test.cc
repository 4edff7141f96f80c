#include "sw/slam/pose_graph.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "sw/slam/pose_graph_optimizer.h"

namespace covis::slam {
namespace {

// A camera walking once around a 1 m circle, looking at its centre: `n` poses, the last next to the first.
std::vector<Eigen::Isometry3d> Circle(int n) {
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n;
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(std::cos(a), 0.1 * std::sin(3 * a), std::sin(a));
    t.linear() = Eigen::AngleAxisd(-a - M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    poses.push_back(t);
  }
  return poses;
}

PoseGraphEdge Edge(const std::vector<Eigen::Isometry3d>& truth, int from, int to, EdgeKind kind, const Vector6d& noise, double sigma_rot,
                   double sigma_t) {
  PoseGraphEdge e;
  e.from = from;
  e.to = to;
  e.kind = kind;
  e.measurement = ExpSe3(noise) * (truth[static_cast<size_t>(from)].inverse() * truth[static_cast<size_t>(to)]);
  Vector6d d;
  d << Eigen::Vector3d::Constant(1 / (sigma_rot * sigma_rot)), Eigen::Vector3d::Constant(1 / (sigma_t * sigma_t));
  e.information = d.asDiagonal();
  return e;
}

double PositionRmse(const PoseGraph& g, const std::vector<Eigen::Isometry3d>& truth) {
  double s = 0;
  for (size_t i = 0; i < truth.size(); ++i) {
    s += ((truth[0] * g.poses[0].inverse() * g.poses[i]).translation() - truth[i].translation()).squaredNorm();
  }
  return std::sqrt(s / truth.size());
}

// Odometry with noise, chained into drifting initial poses, and loop closures between the two ends.
PoseGraph DriftedLoop(const std::vector<Eigen::Isometry3d>& truth, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> rot(0, 0.01), trans(0, 0.01);
  PoseGraph g;
  const int n = static_cast<int>(truth.size());
  g.AddNode(truth[0]);
  for (int i = 1; i < n; ++i) {
    Vector6d noise;
    noise << rot(rng), rot(rng), rot(rng), trans(rng), trans(rng), trans(rng);
    g.edges.push_back(Edge(truth, i - 1, i, EdgeKind::kRecent, noise, 0.01, 0.01));
    g.AddNode(g.poses.back() * g.edges.back().measurement);
  }
  for (int k = 0; k < 3; ++k) g.edges.push_back(Edge(truth, k, n - 3 + k, EdgeKind::kLoopClosure, Vector6d::Zero(), 0.002, 0.002));
  return g;
}

TEST(PoseGraph, OptimisationRecoversAPerturbedLoop) {
  const std::vector<Eigen::Isometry3d> truth = Circle(60);
  std::mt19937_64 rng(9);
  std::normal_distribution<double> small(0, 0.001), big(0, 0.05);
  PoseGraph g;
  for (size_t i = 0; i < truth.size(); ++i) {
    Vector6d kick;
    kick << big(rng), big(rng), big(rng), big(rng), big(rng), big(rng);  // 3 degrees and 5 cm per axis
    g.AddNode(i == 0 ? truth[0] : ExpSe3(kick) * truth[i]);
  }
  const int n = static_cast<int>(truth.size());
  for (int i = 1; i < n; ++i) {
    for (int back = 1; back <= 3 && i - back >= 0; ++back) {
      Vector6d noise;
      noise << small(rng), small(rng), small(rng), small(rng), small(rng), small(rng);
      g.edges.push_back(Edge(truth, i - back, i, back == 1 ? EdgeKind::kRecent : EdgeKind::kKeyframe, noise, 0.001, 0.001));
    }
  }
  g.edges.push_back(Edge(truth, 0, n - 1, EdgeKind::kLoopClosure, Vector6d::Zero(), 0.001, 0.001));
  const double before = PositionRmse(g, truth);
  ASSERT_GT(before, 0.05);
  const PoseGraphReport r = OptimisePoseGraph(&g, PoseGraphOptions{});
  const double after = PositionRmse(g, truth);
  EXPECT_LT(after, 0.005) << before << " -> " << after;
  EXPECT_EQ(r.pruned, 0);
  EXPECT_TRUE(g.poses[0].isApprox(truth[0], 1e-12));  // node 0 is fixed
  EXPECT_LT(r.final_cost, r.initial_cost);
}

TEST(PoseGraph, ALoopClosureRemovesMostOfTheOdometrysDrift) {
  const std::vector<Eigen::Isometry3d> truth = Circle(60);
  PoseGraph g = DriftedLoop(truth, 5);
  const auto end_error = [&] { return (g.poses.back().translation() - truth.back().translation()).norm(); };
  const double before = PositionRmse(g, truth), end_before = end_error();
  ASSERT_GT(end_before, 0.1);  // the chained odometry has drifted
  for (const PoseGraphEdge& e : g.edges) {
    if (e.kind == EdgeKind::kLoopClosure) {
      EXPECT_GT(EdgeChi2(g, e), 100);
    }
  }
  OptimisePoseGraph(&g, PoseGraphOptions{});
  EXPECT_LT(end_error(), end_before / 5);
  EXPECT_LT(PositionRmse(g, truth), before * 0.7);
}

TEST(PoseGraph, PrunesAWrongLoopClosureButNeverANodesLastEdge) {
  const std::vector<Eigen::Isometry3d> truth = Circle(60);
  PoseGraph g = DriftedLoop(truth, 6);
  Vector6d wrong;
  wrong << 0.3, 0, 0, 0.5, 0.2, 0;  // 17 degrees and half a metre off
  g.edges.push_back(Edge(truth, 10, 40, EdgeKind::kLoopClosure, wrong, 0.01, 0.01));  // as certain as the odometry
  // A node whose only edge is wrong keeps it: the node would otherwise float free.
  g.AddNode(truth[5]);
  g.edges.push_back(Edge(truth, 5, 60, EdgeKind::kRecent, wrong, 0.01, 0.01));
  const PoseGraphReport r = OptimisePoseGraph(&g, PoseGraphOptions{});
  EXPECT_GE(r.pruned, 1);
  const PoseGraphEdge& wrong_loop = g.edges[g.edges.size() - 2];
  EXPECT_TRUE(wrong_loop.pruned);
  EXPECT_FALSE(g.edges.back().pruned);
  // The result is the one the graph without the wrong edge gives.
  PoseGraph first(g);
  first.poses.pop_back();
  PoseGraph clean = DriftedLoop(truth, 6);
  OptimisePoseGraph(&clean, PoseGraphOptions{});
  EXPECT_LT(std::fabs(PositionRmse(first, truth) - PositionRmse(clean, truth)), 0.002);
}

TEST(PoseGraph, ResidualIsZeroForConsistentPosesAndOptionsAreChecked) {
  const std::vector<Eigen::Isometry3d> truth = Circle(8);
  PoseGraph g;
  for (const auto& t : truth) g.AddNode(t);
  g.edges.push_back(Edge(truth, 2, 5, EdgeKind::kKeyframe, Vector6d::Zero(), 0.01, 0.01));
  EXPECT_LT(EdgeResidual(g, g.edges[0]).norm(), 1e-12);
  PoseGraphEdge dangling = g.edges[0];  // to a node the graph does not have
  dangling.to = 9;
  g.edges.push_back(dangling);
  EXPECT_THROW(OptimisePoseGraph(&g, PoseGraphOptions{}), InputError);
  PoseGraphOptions bad;
  bad.prune_rounds = 0;
  EXPECT_THROW(bad.Check(), InputError);
}

TEST(PoseGraph, G2oFileHoldsVerticesEdgesAndInformationInG2oCoordinates) {
  const std::vector<Eigen::Isometry3d> truth = Circle(4);
  PoseGraph g;
  for (const auto& t : truth) g.AddNode(t);
  PoseGraphEdge e;
  e.from = 0;
  e.to = 1;
  e.measurement = Eigen::Isometry3d::Identity();
  e.information = Matrix6d::Identity() * 100.0;
  g.edges.push_back(e);
  e.to = 2;
  e.pruned = true;
  g.edges.push_back(e);
  const std::string path = (std::filesystem::temp_directory_path() / "covis_slam_graph.g2o").string();
  WriteG2o(path, g);
  std::ifstream in(path);
  int vertices = 0, edges = 0, pruned = 0, fixed = 0;
  std::vector<double> info;
  for (std::string line; std::getline(in, line);) {
    std::istringstream w(line);
    std::string tag;
    w >> tag;
    if (tag == "VERTEX_SE3:QUAT") ++vertices;
    if (tag == "FIX") ++fixed;
    if (tag == "#") ++pruned;
    if (tag == "EDGE_SE3:QUAT") {
      ++edges;
      double x;
      for (int k = 0; k < 9; ++k) w >> x;  // ids and the 7 numbers of the measurement
      while (w >> x) info.push_back(x);
    }
  }
  EXPECT_EQ(vertices, 4);
  EXPECT_EQ(fixed, 1);
  EXPECT_EQ(edges, 1);
  EXPECT_EQ(pruned, 1);
  ASSERT_EQ(info.size(), 21u);
  // An identity measurement: g2o's translation block is ours, its quaternion-vector block 4x ours (q.vec = w / 2).
  EXPECT_NEAR(info[0], 100, 1e-9);       // (x, x)
  EXPECT_NEAR(info[15], 400, 1e-9);      // (qx, qx): row 3 starts at index 6 + 5 + 4 = 15
  EXPECT_NEAR(info[1], 0, 1e-9);
}

}  // namespace
}  // namespace covis::slam
