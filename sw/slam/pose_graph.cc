#include "sw/slam/pose_graph.h"

#include <ostream>
#include <iomanip>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"

namespace covis::slam {

const char* EdgeKindName(EdgeKind kind) {
  switch (kind) {
    case EdgeKind::kRecent: return "recent";
    case EdgeKind::kKeyframe: return "keyframe";
    case EdgeKind::kLoopClosure: return "loop";
    case EdgeKind::kNoMotion: return "no_motion";
  }
  return "?";
}

Vector6d EdgeResidual(const PoseGraph& graph, const PoseGraphEdge& edge) {
  const Eigen::Isometry3d estimate = graph.poses[static_cast<size_t>(edge.from)].inverse() * graph.poses[static_cast<size_t>(edge.to)];
  return LogSe3(estimate * edge.measurement.inverse());
}

double EdgeChi2(const PoseGraph& graph, const PoseGraphEdge& edge) {
  const Vector6d e = EdgeResidual(graph, edge);
  return e.dot(edge.information * e);
}

namespace {

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

// g2o's EdgeSE3 error is (t, q.vec) of D = inv(Z) inv(T_from) T_to. With inv(T_from) T_to = exp(delta) Z (our
// tangent delta = (w, v)) and small delta: rotation of D = R_z^T w, so q.vec = R_z^T w / 2, and t_D = R_z^T (w x t_z + v).
Matrix6d G2oInformation(const PoseGraphEdge& e) {
  const Eigen::Matrix3d rt = e.measurement.rotation().transpose();
  Matrix6d b = Matrix6d::Zero();
  b.block<3, 3>(0, 0) = -rt * Hat(e.measurement.translation());
  b.block<3, 3>(0, 3) = rt;
  b.block<3, 3>(3, 0) = 0.5 * rt;
  const Matrix6d b_inv = b.inverse();
  const Matrix6d out = b_inv.transpose() * e.information * b_inv;
  return 0.5 * (out + out.transpose());
}

void WritePose(std::ostream& out, const Eigen::Isometry3d& t) {
  Eigen::Quaterniond q(t.rotation());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;
  const Eigen::Vector3d p = t.translation();
  out << p.x() << " " << p.y() << " " << p.z() << " " << q.x() << " " << q.y() << " " << q.z() << " " << q.w();
}

}  // namespace

void WriteG2o(const std::string& path, const PoseGraph& graph) {
  WriteFileAtomically(path, [&](std::ostream& out) {
    out << std::setprecision(12);
    for (size_t i = 0; i < graph.poses.size(); ++i) {
      out << "VERTEX_SE3:QUAT " << i << " ";
      WritePose(out, graph.poses[i]);
      out << "\n";
    }
    if (!graph.poses.empty()) out << "FIX 0\n";
    for (const PoseGraphEdge& e : graph.edges) {
      if (e.pruned) out << "# pruned (" << EdgeKindName(e.kind) << ", chi2 " << e.chi2 << "): ";
      out << "EDGE_SE3:QUAT " << e.from << " " << e.to << " ";
      WritePose(out, e.measurement);
      const Matrix6d info = G2oInformation(e);
      for (int r = 0; r < 6; ++r) {
        for (int c = r; c < 6; ++c) out << " " << info(r, c);
      }
      out << "\n";
    }
  });
}

}  // namespace covis::slam
