#include "sw/sfm/bundle_adjustment.h"

#include <algorithm>
#include <cmath>
#include <array>
#include <memory>

#include <ceres/ceres.h>

#include "sw/core/error.h"
#include "sw/sfm/pose_manifold.h"
#include "sw/sfm/reprojection_cost.h"

namespace covis::sfm {
namespace {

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
  const int keyframes = static_cast<int>(map->keyframes.size());
  std::vector<char> optimised(keyframes, 0);
  for (int k : window) optimised[k] = 1;
  std::vector<int> point_ids;
  for (int k : window) {
    for (int p : map->keyframes[k].point_of) {
      if (p >= 0 && !map->points[p].bad) point_ids.push_back(p);
    }
  }
  std::sort(point_ids.begin(), point_ids.end());
  point_ids.erase(std::unique(point_ids.begin(), point_ids.end()), point_ids.end());

  // Pose blocks in PoseManifold layout, one per keyframe that observes a point of the window.
  std::vector<int> block_of(keyframes, -1);
  std::vector<int> block_keyframe;
  std::vector<std::array<double, PoseManifold::kAmbientSize>> blocks;
  std::vector<char> fixed;
  int fixed_count = 0;
  for (int p : point_ids) {
    for (const Observation& o : map->points[p].observations) {
      if (block_of[o.keyframe] >= 0) continue;
      block_of[o.keyframe] = static_cast<int>(blocks.size());
      block_keyframe.push_back(o.keyframe);
      const Pose& pose = map->keyframes[o.keyframe].pose;
      std::array<double, PoseManifold::kAmbientSize> b;
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) b[3 * r + c] = pose.R(r, c);
        b[9 + r] = pose.t(r);
      }
      blocks.push_back(b);
      fixed.push_back(!optimised[o.keyframe]);
      fixed_count += !optimised[o.keyframe];
    }
  }
  // Gauge: a monocular window is free in position, rotation and scale (7 DoF). Keyframes outside it that see its
  // points fix all of them; while fewer than min_fixed_poses do (the first keyframes of a map segment), the oldest
  // keyframes of the window are held as well: one fixed pose leaves the scale free, and the optimiser then moves
  // it in every window of the segment's start, which later windows cannot undo.
  const int wanted_fixed = std::min<int>(options.min_fixed_poses, static_cast<int>(window.size()) - 1);
  for (int k : window) {
    if (fixed_count >= wanted_fixed) break;
    if (block_of[k] >= 0 && !fixed[block_of[k]]) {
      fixed[block_of[k]] = 1;
      ++fixed_count;
    }
  }
  if (fixed_count == 0 && !blocks.empty()) {
    fixed[0] = 1;
    ++fixed_count;
  }

  std::vector<double> level_inv_sigma(32, 1.0);
  for (size_t l = 1; l < level_inv_sigma.size(); ++l) level_inv_sigma[l] = level_inv_sigma[l - 1] / scale_factor;

  // One loss and one manifold serve every block; the problem must not delete them.
  ceres::HuberLoss loss(options.huber_px);
  PoseManifold manifold;
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  std::vector<Eigen::Vector3d> X(point_ids.size());
  for (size_t i = 0; i < point_ids.size(); ++i) X[i] = map->points[point_ids[i]].X;
  const ReprojectionCost::Intrinsics intrinsics{camera.fx, camera.fy, camera.cx, camera.cy};
  double initial_sq = 0;
  for (size_t i = 0; i < point_ids.size(); ++i) {
    const MapPoint& mp = map->points[point_ids[i]];
    for (const Observation& o : mp.observations) {
      const Keyframe& kf = map->keyframes[o.keyframe];
      const cv::Point2f& px = kf.features.pixels[o.keypoint];
      const int level = std::clamp(kf.features.keypoints[o.keypoint].octave, 0, 31);
      auto* cost = new ReprojectionCost(px.x, px.y, intrinsics, level_inv_sigma[level]);
      problem.AddResidualBlock(cost, &loss, blocks[block_of[o.keyframe]].data(), X[i].data());
      const double r = Residual(kf.pose, mp.X, px, camera);
      initial_sq += std::isfinite(r) ? r * r : 0;
      ++report.observations;
    }
  }
  if (report.observations == 0) return report;
  // Points are eliminated first (Schur complement onto the poses); giving the ordering skips Ceres' search for it.
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (auto& x : X) ordering->AddElementToGroup(x.data(), 0);
  for (size_t b = 0; b < blocks.size(); ++b) {
    problem.SetManifold(blocks[b].data(), &manifold);
    if (fixed[b]) problem.SetParameterBlockConstant(blocks[b].data());
    ordering->AddElementToGroup(blocks[b].data(), 1);
  }
  ceres::Solver::Options solver;
  // The reduced camera system has 6 unknowns per window keyframe (a few dozen): dense beats sparse Cholesky.
  solver.linear_solver_type = ceres::DENSE_SCHUR;
  solver.linear_solver_ordering = ordering;
  solver.max_num_iterations = options.max_iterations;
  solver.num_threads = options.threads;
  solver.minimizer_progress_to_stdout = false;
  solver.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(solver, &problem, &summary);
  report.iterations = static_cast<int>(summary.iterations.size());

  for (size_t b = 0; b < blocks.size(); ++b) {
    if (fixed[b]) continue;
    Pose& pose = map->keyframes[block_keyframe[b]].pose;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) pose.R(r, c) = blocks[b][3 * r + c];
      pose.t(r) = blocks[b][9 + r];
    }
  }
  double final_sq = 0;
  int final_n = 0;
  for (size_t i = 0; i < point_ids.size(); ++i) {
    MapPoint& mp = map->points[point_ids[i]];
    mp.X = X[i];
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
  report.poses = static_cast<int>(blocks.size());
  report.fixed_poses = fixed_count;
  report.points = static_cast<int>(point_ids.size());
  report.initial_rms_px = std::sqrt(initial_sq / report.observations);
  report.final_rms_px = final_n ? std::sqrt(final_sq / final_n) : 0;
  return report;
}

}  // namespace covis::sfm
