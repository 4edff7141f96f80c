#include "sw/sfm/pose_manifold.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace covis::sfm {
namespace {

using RowMajor3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

Eigen::Matrix3d Exp(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  // Second-order series below 1e-8 rad: AngleAxis would divide by the (vanishing) angle.
  if (angle < 1e-8) return Eigen::Matrix3d::Identity() + Hat(w) + 0.5 * Hat(w) * Hat(w);
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

Eigen::Vector3d Log(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace

bool PoseManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  const Eigen::Map<const RowMajor3> R(x);
  const Eigen::Map<const Eigen::Vector3d> w(delta);
  Eigen::Map<RowMajor3> R_plus(x_plus_delta);
  R_plus = Exp(w) * R;
  for (int i = 0; i < 3; ++i) x_plus_delta[9 + i] = x[9 + i] + delta[3 + i];
  return true;
}

bool PoseManifold::PlusJacobian(const double* x, double* jacobian) const {
  // d(exp([w]x) R)/dw_k at w = 0 is [e_k]x R; the translation part is the identity.
  Eigen::Map<Eigen::Matrix<double, kAmbientSize, kTangentSize, Eigen::RowMajor>> J(jacobian);
  J.setZero();
  const Eigen::Map<const RowMajor3> R(x);
  for (int k = 0; k < 3; ++k) {
    const RowMajor3 dR = Hat(Eigen::Vector3d::Unit(k)) * R;
    for (int i = 0; i < 9; ++i) J(i, k) = dR.data()[i];
  }
  J.block<3, 3>(9, 3).setIdentity();
  return true;
}

bool PoseManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  const Eigen::Map<const RowMajor3> Ry(y), Rx(x);
  Eigen::Map<Eigen::Vector3d> w(y_minus_x);
  w = Log(Ry * Rx.transpose());
  for (int i = 0; i < 3; ++i) y_minus_x[3 + i] = y[9 + i] - x[9 + i];
  return true;
}

bool PoseManifold::MinusJacobian(const double* x, double* jacobian) const {
  // The columns [e_k]x R of the rotation part of PlusJacobian are orthogonal with squared norm 2 (Frobenius), so
  // its left inverse -- the derivative of Minus at y = x -- is its transpose halved.
  double plus[kAmbientSize * kTangentSize];
  PlusJacobian(x, plus);
  const Eigen::Map<const Eigen::Matrix<double, kAmbientSize, kTangentSize, Eigen::RowMajor>> P(plus);
  Eigen::Map<Eigen::Matrix<double, kTangentSize, kAmbientSize, Eigen::RowMajor>> J(jacobian);
  J = P.transpose();
  J.topRows<3>() *= 0.5;
  return true;
}

}  // namespace covis::sfm
