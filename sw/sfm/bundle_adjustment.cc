#include "sw/sfm/bundle_adjustment.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <ceres/ceres.h>
#include <ceres/rotation.h>

#include "sw/core/error.h"

namespace covis::sfm {
namespace {

struct Reprojection {
  Reprojection(double u, double v, double fx, double fy, double cx, double cy, double inv_sigma)
      : u(u), v(v), fx(fx), fy(fy), cx(cx), cy(cy), inv_sigma(inv_sigma) {}
  template <typename T>
  bool operator()(const T* rotation, const T* translation, const T* point, T* residual) const {
    T p[3];
    ceres::AngleAxisRotatePoint(rotation, point, p);
    p[0] += translation[0];
    p[1] += translation[1];
    p[2] += translation[2];
    if (p[2] <= T(1e-6)) p[2] = T(1e-6);  // keeps the residual finite for a point that crossed the camera
    residual[0] = (T(fx) * p[0] / p[2] + T(cx) - T(u)) * T(inv_sigma);
    residual[1] = (T(fy) * p[1] / p[2] + T(cy) - T(v)) * T(inv_sigma);
    return true;
  }
  double u, v, fx, fy, cx, cy, inv_sigma;
};

struct PoseBlock {
  double rotation[3];
  double translation[3];
};

double Residual(const Pose& pose, const Eigen::Vector3d& X, const cv::Point2f& px, const Camera& cam) {
  const Eigen::Vector3d p = pose.Apply(X);
  if (p.z() <= 0) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d uv = cam.Project(p);
  return std::hypot(uv.x() - px.x, uv.y() - px.y);
}

}  // namespace

void BundleAdjustmentOptions::Check() const {
  if (max_iterations < 1) throw InputError("bundle adjustment: max_iterations must be >= 1");
  if (!(huber_px > 0) || !(outlier_px > 0)) throw InputError("bundle adjustment: thresholds must be positive");
  if (threads < 1) throw InputError("bundle adjustment: threads must be >= 1");
  if (min_fixed_poses < 1) throw InputError("bundle adjustment: min_fixed_poses must be >= 1");
}

BundleAdjustmentReport LocalBundleAdjust(Map* map, const std::vector<int>& window, const Camera& camera,
                                         const BundleAdjustmentOptions& options, float scale_factor) {
  options.Check();
  BundleAdjustmentReport report;
  if (window.empty()) return report;
  const std::set<int> optimised(window.begin(), window.end());
  std::set<int> point_ids;
  for (int k : window) {
    for (int p : map->keyframes[k].point_of) {
      if (p >= 0 && !map->points[p].bad) point_ids.insert(p);
    }
  }
  std::map<int, PoseBlock> poses;
  std::set<int> fixed;
  for (int p : point_ids) {
    for (const Observation& o : map->points[p].observations) {
      if (!poses.count(o.keyframe)) {
        PoseBlock b;
        const Eigen::Matrix3d R = map->keyframes[o.keyframe].pose.R;
        ceres::RotationMatrixToAngleAxis(ceres::ColumnMajorAdapter3x3(R.data()), b.rotation);
        for (int i = 0; i < 3; ++i) b.translation[i] = map->keyframes[o.keyframe].pose.t(i);
        poses[o.keyframe] = b;
      }
      if (!optimised.count(o.keyframe)) fixed.insert(o.keyframe);
    }
  }
  // Gauge: a monocular window is free in position, rotation and scale (7 DoF). Keyframes outside it that see its
  // points fix all of them; while fewer than min_fixed_poses do (the first keyframes of a map segment), the oldest
  // keyframes of the window are held as well: one fixed pose leaves the scale free, and the optimiser then moves
  // it in every window of the segment's start, which later windows cannot undo.
  for (int k : window) {
    if (static_cast<int>(fixed.size()) >= std::min<int>(options.min_fixed_poses, static_cast<int>(window.size()) - 1)) break;
    fixed.insert(k);
  }
  if (fixed.empty()) fixed.insert(*optimised.begin());

  std::vector<double> level_inv_sigma(32, 1.0);
  for (size_t l = 1; l < level_inv_sigma.size(); ++l) level_inv_sigma[l] = level_inv_sigma[l - 1] / scale_factor;

  ceres::Problem problem;
  std::map<int, Eigen::Vector3d> X;
  for (int p : point_ids) X[p] = map->points[p].X;
  double initial_sq = 0;
  for (int p : point_ids) {
    for (const Observation& o : map->points[p].observations) {
      const Keyframe& kf = map->keyframes[o.keyframe];
      const cv::Point2f& px = kf.features.pixels[o.keypoint];
      const int level = std::clamp(kf.features.keypoints[o.keypoint].octave, 0, 31);
      auto* cost = new ceres::AutoDiffCostFunction<Reprojection, 2, 3, 3, 3>(
          new Reprojection(px.x, px.y, camera.fx, camera.fy, camera.cx, camera.cy, level_inv_sigma[level]));
      PoseBlock& b = poses[o.keyframe];
      problem.AddResidualBlock(cost, new ceres::HuberLoss(options.huber_px), b.rotation, b.translation, X[p].data());
      const double r = Residual(kf.pose, map->points[p].X, px, camera);
      initial_sq += std::isfinite(r) ? r * r : 0;
      ++report.observations;
    }
  }
  if (report.observations == 0) return report;
  for (auto& [k, b] : poses) {
    if (fixed.count(k)) {
      problem.SetParameterBlockConstant(b.rotation);
      problem.SetParameterBlockConstant(b.translation);
    }
  }
  ceres::Solver::Options solver;
  solver.linear_solver_type = ceres::SPARSE_SCHUR;
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = options.threads;
  solver.minimizer_progress_to_stdout = false;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  report.iterations = static_cast<int>(summary.iterations.size());

  for (auto& [k, b] : poses) {
    if (fixed.count(k)) continue;
    Eigen::Matrix3d R;
    ceres::AngleAxisToRotationMatrix(b.rotation, ceres::ColumnMajorAdapter3x3(R.data()));
    map->keyframes[k].pose.R = R;
    map->keyframes[k].pose.t = Eigen::Vector3d(b.translation[0], b.translation[1], b.translation[2]);
  }
  double final_sq = 0;
  int final_n = 0;
  for (int p : point_ids) {
    MapPoint& mp = map->points[p];
    mp.X = X[p];
    std::vector<Observation> kept;
    for (const Observation& o : mp.observations) {
      Keyframe& kf = map->keyframes[o.keyframe];
      const double r = Residual(kf.pose, mp.X, kf.features.pixels[o.keypoint], camera);
      const int level = std::clamp(kf.features.keypoints[o.keypoint].octave, 0, 31);
      if (std::isfinite(r) && r * level_inv_sigma[level] <= options.outlier_px) {
        kept.push_back(o);
        final_sq += r * r;
        ++final_n;
      } else {
        kf.point_of[o.keypoint] = -1;
        ++report.removed_observations;
      }
    }
    mp.observations = std::move(kept);
    if (mp.observations.size() < 2) {
      mp.bad = true;
      for (const Observation& o : mp.observations) map->keyframes[o.keyframe].point_of[o.keypoint] = -1;
      mp.observations.clear();
    }
  }
  report.poses = static_cast<int>(poses.size());
  report.fixed_poses = static_cast<int>(fixed.size());
  report.points = static_cast<int>(point_ids.size());
  report.initial_rms_px = std::sqrt(initial_sq / report.observations);
  report.final_rms_px = final_n ? std::sqrt(final_sq / final_n) : 0;
  return report;
}

}  // namespace covis::sfm
