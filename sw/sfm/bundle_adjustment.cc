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

// The window's unknowns: the points its keyframes observe and a pose block for every keyframe observing them.
struct WindowProblem {
  std::vector<int> point_ids;      // sorted, once each
  std::vector<Eigen::Vector3d> X;  // per point_ids entry
  std::vector<int> block_of;       // per keyframe of the map: its pose block, or -1
  std::vector<int> block_keyframe;  // per block
  std::vector<std::array<double, PoseManifold::kAmbientSize>> blocks;  // PoseManifold layout
  std::vector<char> fixed;         // per block
  int fixed_count = 0;
};

std::vector<int> WindowPoints(const Map& map, const std::vector<int>& window) {
  std::vector<int> point_ids;
  for (int k : window) {
    for (int p : map.keyframes[k].point_of) {
      if (p >= 0 && !map.points[p].bad) point_ids.push_back(p);
    }
  }
  std::sort(point_ids.begin(), point_ids.end());
  point_ids.erase(std::unique(point_ids.begin(), point_ids.end()), point_ids.end());
  return point_ids;
}

std::array<double, PoseManifold::kAmbientSize> ToBlock(const Pose& pose) {
  std::array<double, PoseManifold::kAmbientSize> b;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) b[3 * r + c] = pose.R(r, c);
    b[9 + r] = pose.t(r);
  }
  return b;
}

void FromBlock(const std::array<double, PoseManifold::kAmbientSize>& b, Pose* pose) {
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose->R(r, c) = b[3 * r + c];
    pose->t(r) = b[9 + r];
  }
}

// Points of the window, and one pose block per keyframe observing them; keyframes outside the window are fixed.
WindowProblem GatherWindow(const Map& map, const std::vector<int>& window) {
  const int keyframes = static_cast<int>(map.keyframes.size());
  std::vector<char> optimised(keyframes, 0);
  for (int k : window) optimised[k] = 1;
  WindowProblem w;
  w.point_ids = WindowPoints(map, window);
  w.block_of.assign(keyframes, -1);
  for (int p : w.point_ids) {
    for (const Observation& o : map.points[p].observations) {
      if (w.block_of[o.keyframe] >= 0) continue;
      w.block_of[o.keyframe] = static_cast<int>(w.blocks.size());
      w.block_keyframe.push_back(o.keyframe);
      w.blocks.push_back(ToBlock(map.keyframes[o.keyframe].pose));
      w.fixed.push_back(!optimised[o.keyframe]);
      w.fixed_count += !optimised[o.keyframe];
    }
  }
  w.X.resize(w.point_ids.size());
  for (size_t i = 0; i < w.point_ids.size(); ++i) w.X[i] = map.points[w.point_ids[i]].X;
  return w;
}

// Gauge: a monocular window is free in position, rotation and scale (7 DoF). Keyframes outside it that see its
// points fix all of them; while fewer than min_fixed_poses do (the first keyframes of a map segment), the oldest
// keyframes of the window are held as well: one fixed pose leaves the scale free, and the optimiser then moves
// it in every window of the segment's start, which later windows cannot undo.
void FixGauge(const std::vector<int>& window, int min_fixed_poses, WindowProblem* w) {
  const int wanted_fixed = std::min<int>(min_fixed_poses, static_cast<int>(window.size()) - 1);
  for (int k : window) {
    if (w->fixed_count >= wanted_fixed) break;
    if (w->block_of[k] >= 0 && !w->fixed[w->block_of[k]]) {
      w->fixed[w->block_of[k]] = 1;
      ++w->fixed_count;
    }
  }
  if (w->fixed_count == 0 && !w->blocks.empty()) {
    w->fixed[0] = 1;
    ++w->fixed_count;
  }
}

// 1 / sigma of a keypoint per pyramid level: the level's scale grows by scale_factor per level.
std::vector<double> LevelInvSigma(float scale_factor) {
  std::vector<double> level_inv_sigma(32, 1.0);
  for (size_t l = 1; l < level_inv_sigma.size(); ++l) level_inv_sigma[l] = level_inv_sigma[l - 1] / scale_factor;
  return level_inv_sigma;
}

int PyramidLevel(const Keyframe& kf, int keypoint) { return std::clamp(kf.features.keypoints[keypoint].octave, 0, 31); }

// One reprojection residual per observation of a window point; returns the sum of the squared pixel residuals
// before optimisation, and counts the observations in *observations.
double AddResiduals(const Map& map, const Camera& camera, const std::vector<double>& level_inv_sigma, ceres::LossFunction* loss,
                    WindowProblem* w, ceres::Problem* problem, int* observations) {
  const ReprojectionCost::Intrinsics intrinsics{camera.fx, camera.fy, camera.cx, camera.cy};
  double initial_sq = 0;
  for (size_t i = 0; i < w->point_ids.size(); ++i) {
    const MapPoint& mp = map.points[w->point_ids[i]];
    for (const Observation& o : mp.observations) {
      const Keyframe& kf = map.keyframes[o.keyframe];
      const cv::Point2f& px = kf.features.pixels[o.keypoint];
      auto* cost = new ReprojectionCost(px.x, px.y, intrinsics, level_inv_sigma[PyramidLevel(kf, o.keypoint)]);
      problem->AddResidualBlock(cost, loss, w->blocks[w->block_of[o.keyframe]].data(), w->X[i].data());
      const double r = Residual(kf.pose, mp.X, px, camera);
      initial_sq += std::isfinite(r) ? r * r : 0;
      ++*observations;
    }
  }
  return initial_sq;
}

// Runs the solver; returns its iteration count.
int Solve(const BundleAdjustmentOptions& options, ceres::Manifold* manifold, WindowProblem* w, ceres::Problem* problem) {
  // Points are eliminated first (Schur complement onto the poses); giving the ordering skips Ceres' search for it.
  auto ordering = std::make_shared<ceres::ParameterBlockOrdering>();
  for (auto& x : w->X) ordering->AddElementToGroup(x.data(), 0);
  for (size_t b = 0; b < w->blocks.size(); ++b) {
    problem->SetManifold(w->blocks[b].data(), manifold);
    if (w->fixed[b]) problem->SetParameterBlockConstant(w->blocks[b].data());
    ordering->AddElementToGroup(w->blocks[b].data(), 1);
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
  ceres::Solve(solver, problem, &summary);
  return static_cast<int>(summary.iterations.size());
}

// The adjusted poses and points back into the map; observations beyond outlier_px (scaled by the pyramid level)
// leave it, and so does a point left with fewer than two. Fills the report's removed_observations and
// final_rms_px.
void StoreResult(const WindowProblem& w, const Camera& camera, const std::vector<double>& level_inv_sigma, double outlier_px,
                 Map* map, BundleAdjustmentReport* report) {
  for (size_t b = 0; b < w.blocks.size(); ++b) {
    if (!w.fixed[b]) FromBlock(w.blocks[b], &map->keyframes[w.block_keyframe[b]].pose);
  }
  double final_sq = 0;
  int final_n = 0;
  for (size_t i = 0; i < w.point_ids.size(); ++i) {
    MapPoint& mp = map->points[w.point_ids[i]];
    mp.X = w.X[i];
    std::vector<Observation> kept;
    for (const Observation& o : mp.observations) {
      Keyframe& kf = map->keyframes[o.keyframe];
      const double r = Residual(kf.pose, mp.X, kf.features.pixels[o.keypoint], camera);
      if (std::isfinite(r) && r * level_inv_sigma[PyramidLevel(kf, o.keypoint)] <= outlier_px) {
        kept.push_back(o);
        final_sq += r * r;
        ++final_n;
      } else {
        kf.point_of[o.keypoint] = -1;
        ++report->removed_observations;
      }
    }
    mp.observations = std::move(kept);
    if (mp.observations.size() < 2) {
      mp.bad = true;
      for (const Observation& o : mp.observations) map->keyframes[o.keyframe].point_of[o.keypoint] = -1;
      mp.observations.clear();
    }
  }
  report->final_rms_px = final_n ? std::sqrt(final_sq / final_n) : 0;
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
  WindowProblem w = GatherWindow(*map, window);
  FixGauge(window, options.min_fixed_poses, &w);
  const std::vector<double> level_inv_sigma = LevelInvSigma(scale_factor);
  // One loss and one manifold serve every block; the problem must not delete them.
  ceres::HuberLoss loss(options.huber_px);
  PoseManifold manifold;
  ceres::Problem::Options problem_options;
  problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  const double initial_sq = AddResiduals(*map, camera, level_inv_sigma, &loss, &w, &problem, &report.observations);
  if (report.observations == 0) return report;
  report.iterations = Solve(options, &manifold, &w, &problem);
  StoreResult(w, camera, level_inv_sigma, options.outlier_px, map, &report);
  report.poses = static_cast<int>(w.blocks.size());
  report.fixed_poses = w.fixed_count;
  report.points = static_cast<int>(w.point_ids.size());
  report.initial_rms_px = std::sqrt(initial_sq / report.observations);
  return report;
}

}  // namespace covis::sfm
