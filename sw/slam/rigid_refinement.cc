#include "sw/slam/rigid_refinement.h"

#include <algorithm>
#include <cmath>

#include "sw/core/error.h"

namespace covis::slam {
namespace {

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

}  // namespace

Eigen::Isometry3d ExpSe3(const Vector6d& delta) {
  const Eigen::Vector3d w = delta.head<3>();
  const double angle = w.norm();
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = angle > 0 ? Eigen::AngleAxisd(angle, w / angle).toRotationMatrix() : Eigen::Matrix3d::Identity();
  // Translation as given (not through the SE(3) left Jacobian): the tangent is SO(3) x R^3, which keeps the
  // pose-graph residual and its information in the same coordinates as the refinement's.
  t.translation() = delta.tail<3>();
  return t;
}

Vector6d LogSe3(const Eigen::Isometry3d& t) {
  const Eigen::AngleAxisd aa(t.rotation());
  Vector6d out;
  out.head<3>() = aa.angle() * aa.axis();
  out.tail<3>() = t.translation();
  return out;
}

void RigidRefinementOptions::Check() const {
  if (iterations < 1) throw InputError("refinement: iterations must be >= 1");
  if (!(convergence > 0)) throw InputError("refinement: convergence must be positive");
}

RefinedMotion RefineRigidMotion(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Matrix3d>& source_cov,
                                const std::vector<Eigen::Vector3d>& target, const std::vector<Eigen::Matrix3d>& target_cov,
                                const std::vector<int>& indices, const Eigen::Isometry3d& initial,
                                const RigidRefinementOptions& options) {
  options.Check();
  if (indices.size() < 3) throw InputError("refinement needs at least 3 correspondences");
  RefinedMotion out;
  out.transform = initial;
  Matrix6d h = Matrix6d::Zero();
  double chi2 = 0;
  // One pass: the normal equations of the current motion (weights from its rotation) and the cost.
  const auto accumulate = [&](const Eigen::Isometry3d& t, Vector6d* g) {
    h.setZero();
    if (g) g->setZero();
    chi2 = 0;
    const Eigen::Matrix3d r = t.rotation();
    for (const int i : indices) {
      const Eigen::Vector3d moved = t * source[static_cast<size_t>(i)];
      const Eigen::Vector3d res = moved - target[static_cast<size_t>(i)];
      const Eigen::Matrix3d w = (r * source_cov[static_cast<size_t>(i)] * r.transpose() + target_cov[static_cast<size_t>(i)]).inverse();
      // d(moved) / d(delta) for T' = exp(delta) T: [-[moved]x | I].
      Eigen::Matrix<double, 3, 6> j;
      j.leftCols<3>() = -Hat(moved);
      j.rightCols<3>().setIdentity();
      h += j.transpose() * w * j;
      if (g) *g += j.transpose() * w * res;
      chi2 += res.dot(w * res);
    }
  };
  for (int it = 0; it < options.iterations; ++it) {
    Vector6d g;
    accumulate(out.transform, &g);
    const Vector6d step = -h.ldlt().solve(g);
    if (!step.allFinite()) break;
    const Eigen::Isometry3d next = ExpSe3(step) * out.transform;  // moved' = exp([w]x) moved + v
    const double before = chi2;
    Vector6d unused;
    accumulate(next, &unused);
    if (chi2 > before) {  // Gauss-Newton overshot: keep the better motion
      accumulate(out.transform, nullptr);
      break;
    }
    out.transform = next;
    out.iterations = it + 1;
    if (step.squaredNorm() < options.convergence) break;
  }
  accumulate(out.transform, nullptr);
  out.chi2 = chi2;
  const double dof = 3.0 * static_cast<double>(indices.size()) - 6.0;
  out.variance_factor = dof > 0 ? std::max(1.0, chi2 / dof) : 1.0;
  out.information = h / out.variance_factor;
  return out;
}

}  // namespace covis::slam
