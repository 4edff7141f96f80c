#include "sw/geometry/triangulation.h"

#include <cmath>
#include <algorithm>
#include <limits>

#include <Eigen/SVD>

#include <opencv2/calib3d.hpp>

#include "sw/core/error.h"

namespace covis::geometry {
namespace {

Eigen::Matrix3d Skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

// Linear DLT for one pair (same algebra as cv::triangulatePoints, done in double without Mat round trips).
Eigen::Vector3d Dlt(const Eigen::Matrix<double, 3, 4>& P0, const Eigen::Matrix<double, 3, 4>& P1,
                    const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  Eigen::Matrix4d A;
  A.row(0) = a.x() * P0.row(2) - P0.row(0);
  A.row(1) = a.y() * P0.row(2) - P0.row(1);
  A.row(2) = b.x() * P1.row(2) - P1.row(0);
  A.row(3) = b.y() * P1.row(2) - P1.row(1);
  Eigen::JacobiSVD<Eigen::Matrix4d> svd(A, Eigen::ComputeFullV);
  const Eigen::Vector4d X = svd.matrixV().col(3);
  if (std::abs(X(3)) < 1e-12) return Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  return X.head<3>() / X(3);
}

}  // namespace

Eigen::Matrix3d EssentialFromPoses(const Eigen::Matrix<double, 3, 4>& P0, const Eigen::Matrix<double, 3, 4>& P1) {
  // Relative motion 0 -> 1: R = R1 R0^T, t = t1 - R t0.
  const Eigen::Matrix3d R = P1.leftCols<3>() * P0.leftCols<3>().transpose();
  const Eigen::Vector3d t = P1.col(3) - R * P0.col(3);
  return Skew(t) * R;
}

std::vector<Eigen::Vector3d> Triangulate(const Eigen::Matrix<double, 3, 4>& P0, const Eigen::Matrix<double, 3, 4>& P1,
                                         const std::vector<Eigen::Vector2d>& x0, const std::vector<Eigen::Vector2d>& x1,
                                         TriangulationMethod method) {
  if (x0.size() != x1.size()) throw InputError("Triangulate: point lists differ in length");
  std::vector<Eigen::Vector3d> out(x0.size());
  if (x0.empty()) return out;
  std::vector<Eigen::Vector2d> a = x0, b = x1;
  if (method == TriangulationMethod::kOptimal) {
    const Eigen::Matrix3d E = EssentialFromPoses(P0, P1);
    cv::Mat F(3, 3, CV_64F);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) F.at<double>(r, c) = E(r, c);
    cv::Mat p0(1, static_cast<int>(a.size()), CV_64FC2), p1(1, static_cast<int>(a.size()), CV_64FC2);
    for (size_t i = 0; i < a.size(); ++i) {
      p0.at<cv::Vec2d>(0, static_cast<int>(i)) = {a[i].x(), a[i].y()};
      p1.at<cv::Vec2d>(0, static_cast<int>(i)) = {b[i].x(), b[i].y()};
    }
    cv::Mat c0, c1;
    cv::correctMatches(F, p0, p1, c0, c1);
    for (size_t i = 0; i < a.size(); ++i) {
      const cv::Vec2d u = c0.at<cv::Vec2d>(0, static_cast<int>(i)), v = c1.at<cv::Vec2d>(0, static_cast<int>(i));
      // correctMatches can return NaN for a pair exactly at an epipole; keep the measured pair then.
      if (std::isfinite(u[0]) && std::isfinite(u[1]) && std::isfinite(v[0]) && std::isfinite(v[1])) {
        a[i] = {u[0], u[1]};
        b[i] = {v[0], v[1]};
      }
    }
  }
  for (size_t i = 0; i < a.size(); ++i) out[i] = Dlt(P0, P1, a[i], b[i]);
  return out;
}

double ParallaxAngle(const Eigen::Vector3d& X, const Eigen::Vector3d& c0, const Eigen::Vector3d& c1) {
  const Eigen::Vector3d r0 = (X - c0).normalized(), r1 = (X - c1).normalized();
  return std::acos(std::clamp(r0.dot(r1), -1.0, 1.0));
}

}  // namespace covis::geometry
