#include "sw/geometry/two_view.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <utility>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <opencv2/calib3d.hpp>

#include "sw/core/error.h"
#include "sw/core/cpu_clock.h"

namespace covis::geometry {
namespace {

using covis::ProcessCpuClock;

double Seconds(ProcessCpuClock::time_point since) {
  return std::chrono::duration<double>(ProcessCpuClock::now() - since).count();
}

// Median angle (radians) between the rays x1 and R x0 of the selected pairs, R the rotation that best aligns the
// rays in the least-squares sense (Kabsch): what is left is the flow a translation must explain.
double MedianRotationFreeAngle(const std::vector<Eigen::Vector2d>& x0, const std::vector<Eigen::Vector2d>& x1,
                               const cv::Mat& selected) {
  std::vector<Eigen::Vector3d> a, b;
  Eigen::Matrix3d cross = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < x0.size(); ++i) {
    if (!selected.at<uchar>(static_cast<int>(i))) continue;
    a.push_back(x0[i].homogeneous().normalized());
    b.push_back(x1[i].homogeneous().normalized());
    cross += a.back() * b.back().transpose();
  }
  if (a.empty()) return 0;
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(cross, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d reflection = Eigen::Matrix3d::Identity();
  reflection(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() > 0 ? 1 : -1;
  const Eigen::Matrix3d R = svd.matrixV() * reflection * svd.matrixU().transpose();
  std::vector<double> angle(a.size());
  for (size_t i = 0; i < a.size(); ++i) angle[i] = std::acos(std::clamp((R * a[i]).dot(b[i]), -1.0, 1.0));
  std::nth_element(angle.begin(), angle.begin() + angle.size() / 2, angle.end());
  return angle[angle.size() / 2];
}

// E from normalised correspondences by the route `options` names, and the RANSAC inlier mask; an empty E when
// RANSAC found none.
cv::Mat EssentialMatrix(const std::vector<cv::Point2d>& p0, const std::vector<cv::Point2d>& p1, double focal_px,
                        const TwoViewOptions& options, cv::Mat* mask) {
  cv::Mat E;
  const cv::Mat I = cv::Mat::eye(3, 3, CV_64F);
  if (options.essential == EssentialMethod::kFivePoint) {
    E = cv::findEssentialMat(p0, p1, I, cv::RANSAC, options.ransac_confidence, options.ransac_threshold_px / focal_px, *mask);
  } else {
    // F on normalised coordinates with K = I is E up to the rank/equal-singular-value constraint, which we
    // enforce afterwards; the pixel threshold of the seeds' route scales the same way.
    cv::Mat F = cv::findFundamentalMat(p0, p1, cv::FM_RANSAC, options.ransac_threshold_px / focal_px,
                                       options.ransac_confidence, *mask);
    if (F.rows == 3 && F.cols == 3) {
      cv::Mat w, u, vt;
      cv::SVDecomp(F, w, u, vt);
      const double s = 0.5 * (w.at<double>(0) + w.at<double>(1));
      E = u * cv::Mat::diag((cv::Mat_<double>(3, 1) << s, s, 0)) * vt;
    }
  }
  return E;
}

// Triangulates the pairs selected by `mask` with the pose in *result; those in front of both cameras become
// inliers (result->inlier, result->points, result->inliers). Returns their parallax angles [deg].
std::vector<double> TriangulateInliers(const std::vector<Eigen::Vector2d>& x0, const std::vector<Eigen::Vector2d>& x1,
                                       const cv::Mat& mask, TriangulationMethod method, TwoViewResult* result) {
  Eigen::Matrix<double, 3, 4> P0 = Eigen::Matrix<double, 3, 4>::Zero(), P1;
  P0.leftCols<3>().setIdentity();
  P1.leftCols<3>() = result->R;
  P1.col(3) = result->t;
  std::vector<int> index;
  std::vector<Eigen::Vector2d> a, b;
  for (size_t i = 0; i < x0.size(); ++i) {
    if (mask.at<uchar>(static_cast<int>(i))) {
      index.push_back(static_cast<int>(i));
      a.push_back(x0[i]);
      b.push_back(x1[i]);
    }
  }
  const std::vector<Eigen::Vector3d> X = Triangulate(P0, P1, a, b, method);
  const Eigen::Vector3d c1 = -result->R.transpose() * result->t;
  std::vector<double> parallax;
  for (size_t k = 0; k < X.size(); ++k) {
    if (!X[k].allFinite()) continue;
    const Eigen::Vector3d in1 = result->R * X[k] + result->t;
    if (X[k].z() <= 0 || in1.z() <= 0) continue;
    const double angle = ParallaxAngle(X[k], Eigen::Vector3d::Zero(), c1) * 180.0 / M_PI;
    parallax.push_back(angle);
    result->inlier[index[k]] = 1;
    result->points[index[k]] = X[k];
  }
  result->inliers = static_cast<int>(parallax.size());
  return parallax;
}

// The median and ranked parallax and the flow-to-parallax ratio the baseline tests decide on.
void MeasureParallax(std::vector<double> parallax, double focal_px, const TwoViewOptions& options, TwoViewResult* result) {
  std::nth_element(parallax.begin(), parallax.begin() + parallax.size() / 2, parallax.end());
  result->median_parallax_deg = parallax[parallax.size() / 2];
  result->ranked_parallax_deg = result->median_parallax_deg;
  if (options.parallax_rank > 0) {
    const size_t r = std::min(parallax.size(), static_cast<size_t>(options.parallax_rank)) - 1;
    std::nth_element(parallax.begin(), parallax.begin() + r, parallax.end(), std::greater<double>());
    result->ranked_parallax_deg = parallax[r];
  }
  const double parallax_px = std::tan(result->median_parallax_deg * M_PI / 180.0) * focal_px;
  result->flow_to_parallax = parallax_px > 0 ? result->rotation_free_flow_px / parallax_px : 0;
}

}  // namespace

void TwoViewOptions::Check() const {
  if (!(ransac_threshold_px > 0)) throw InputError("two-view: RANSAC threshold must be positive");
  if (!(ransac_confidence > 0 && ransac_confidence < 1)) throw InputError("two-view: RANSAC confidence must be in (0,1)");
  if (min_inliers < 8) throw InputError("two-view: min_inliers must be at least 8");
  if (!(min_median_parallax_deg >= 0)) throw InputError("two-view: min parallax must be >= 0");
  if (!(min_rotation_free_flow_px >= 0)) throw InputError("two-view: min_rotation_free_flow_px must be >= 0");
  if (parallax_rank < 0) throw InputError("two-view: parallax_rank must be >= 0 (0 = median)");
  if (!(min_flow_to_parallax >= 0)) throw InputError("two-view: min_flow_to_parallax must be >= 0");
}

const char* ToString(TwoViewStatus status) {
  switch (status) {
    case TwoViewStatus::kOk: return "ok";
    case TwoViewStatus::kTooFewMatches: return "too few matches";
    case TwoViewStatus::kDegenerate: return "degenerate essential matrix";
    case TwoViewStatus::kSmallBaseline: return "baseline too small";
  }
  return "?";
}

TwoViewResult EstimateTwoView(const std::vector<Eigen::Vector2d>& x0, const std::vector<Eigen::Vector2d>& x1,
                              double focal_px, const TwoViewOptions& options) {
  options.Check();
  if (x0.size() != x1.size()) throw InputError("two-view: point lists differ in length");
  if (!(focal_px > 0)) throw InputError("two-view: focal length must be positive");
  TwoViewResult result;
  result.inlier.assign(x0.size(), 0);
  result.points.assign(x0.size(), Eigen::Vector3d::Zero());
  if (static_cast<int>(x0.size()) < options.min_inliers) return result;

  auto start = ProcessCpuClock::now();
  std::vector<cv::Point2d> p0(x0.size()), p1(x1.size());
  for (size_t i = 0; i < x0.size(); ++i) {
    p0[i] = {x0[i].x(), x0[i].y()};
    p1[i] = {x1[i].x(), x1[i].y()};
  }
  cv::Mat mask;
  const cv::Mat E = EssentialMatrix(p0, p1, focal_px, options, &mask);
  if (E.rows != 3 || E.cols != 3) {
    result.status = TwoViewStatus::kDegenerate;
    result.essential_seconds = Seconds(start);
    return result;
  }
  cv::Mat R, t;
  result.essential_inliers = cv::countNonZero(mask);
  result.rotation_free_flow_px = MedianRotationFreeAngle(x0, x1, mask) * focal_px;
  const int good = cv::recoverPose(E, p0, p1, cv::Mat::eye(3, 3, CV_64F), R, t, mask);
  result.essential_seconds = Seconds(start);
  if (good < options.min_inliers) {
    // recoverPose counts only points nearer than 50 baselines: many epipolar inliers of which few are that near
    // means the translation is too small for the depth of the scene (slow start, rotation in place), not a
    // degenerate pair -- the caller should wait for more baseline, not drop its reference frame.
    result.status = result.essential_inliers >= options.min_inliers ? TwoViewStatus::kSmallBaseline : TwoViewStatus::kDegenerate;
    return result;
  }
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) result.R(r, c) = R.at<double>(r, c);
    result.t(r) = t.at<double>(r);
  }

  start = ProcessCpuClock::now();
  std::vector<double> parallax = TriangulateInliers(x0, x1, mask, options.triangulation, &result);
  result.triangulation_seconds = Seconds(start);
  if (result.inliers < options.min_inliers) {
    result.status = TwoViewStatus::kDegenerate;
    return result;
  }
  MeasureParallax(std::move(parallax), focal_px, options, &result);
  result.status = BaselineStatus(result, options);
  return result;
}

TwoViewStatus BaselineStatus(const TwoViewResult& r, const TwoViewOptions& options) {
  const bool small = r.ranked_parallax_deg < options.min_median_parallax_deg ||
                     r.rotation_free_flow_px < options.min_rotation_free_flow_px ||
                     r.flow_to_parallax < options.min_flow_to_parallax;
  return small ? TwoViewStatus::kSmallBaseline : TwoViewStatus::kOk;
}

}  // namespace covis::geometry
