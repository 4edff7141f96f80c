#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sw/slam/rigid_refinement.h"

namespace covis::slam {

// Why an edge exists:
//   recent      - the frame against one of the last few frames;
//   keyframe    - against one of the latest keyframes;
//   loop        - against a keyframe sampled from the older ones (a loop-closure candidate that registered);
//   no_motion   - a frame that registered against nothing is tied to its predecessor's pose with a weak prior.
enum class EdgeKind { kRecent, kKeyframe, kLoopClosure, kNoMotion };
const char* EdgeKindName(EdgeKind kind);

struct PoseGraphEdge {
  int from = 0, to = 0;  // node indices, from < to
  EdgeKind kind = EdgeKind::kRecent;
  Eigen::Isometry3d measurement = Eigen::Isometry3d::Identity();  // pose of `to` in `from`: inv(T_from) T_to
  Matrix6d information = Matrix6d::Identity();                    // left-perturbation tangent (rotation first)
  int inliers = 0;
  bool pruned = false;
  double chi2 = 0;       // after the last optimisation
};

// Nodes are camera-to-world poses (T_world_cam) of the depth camera.
struct PoseGraph {
  std::vector<Eigen::Isometry3d> poses;
  std::vector<PoseGraphEdge> edges;
  int AddNode(const Eigen::Isometry3d& pose) {
    poses.push_back(pose);
    return static_cast<int>(poses.size()) - 1;
  }
};

// The edge's residual LogSe3(inv(T_from) T_to inv(measurement)) and its squared Mahalanobis norm.
Vector6d EdgeResidual(const PoseGraph& graph, const PoseGraphEdge& edge);
double EdgeChi2(const PoseGraph& graph, const PoseGraphEdge& edge);

// g2o text format: VERTEX_SE3:QUAT per node, EDGE_SE3:QUAT per kept edge with its information converted to g2o's
// error coordinates (translation, quaternion vector part of inv(measurement) inv(T_from) T_to), FIX 0; pruned edges
// are written as comments so the file loads as the optimised graph.
void WriteG2o(const std::string& path, const PoseGraph& graph);

}  // namespace covis::slam
