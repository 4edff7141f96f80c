#include "sw/eval/alignment.h"

#include <Eigen/SVD>

#include "sw/core/error.h"

namespace covis::eval {

Similarity Align(const Eigen::Matrix3Xd& est, const Eigen::Matrix3Xd& ref, AlignmentKind kind) {
  if (est.cols() != ref.cols()) throw InputError("alignment needs the same number of points on both sides");
  if (est.cols() < 3) throw InputError("alignment needs at least 3 associated poses, got " + std::to_string(est.cols()));
  const Eigen::Vector3d mu_est = est.rowwise().mean();
  const Eigen::Vector3d mu_ref = ref.rowwise().mean();
  const Eigen::Matrix3Xd e = est.colwise() - mu_est;
  const Eigen::Matrix3Xd r = ref.colwise() - mu_ref;
  const Eigen::Matrix3d cov = r * e.transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(cov, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d s = Eigen::Matrix3d::Identity();
  // Reflection guard: the best orthogonal matrix may be a reflection; the closest rotation flips the smallest axis.
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) s(2, 2) = -1;
  Similarity out;
  out.rotation = svd.matrixU() * s * svd.matrixV().transpose();
  if (kind == AlignmentKind::kSim3) {
    const double var_est = e.squaredNorm();
    if (var_est < 1e-18) throw InputError("Sim(3) alignment: the estimated positions do not move");
    out.scale = (svd.singularValues().asDiagonal() * s).trace() / var_est;
  }
  out.translation = mu_ref - out.scale * out.rotation * mu_est;
  return out;
}

}  // namespace covis::eval
