// Fusing: a new keyframe adopts the local map's points that project onto its unassigned keypoints (see
// VisualOdometryOptions::fuse_radius_px).
#include "sw/sfm/visual_odometry.h"

#include <algorithm>
#include <cmath>

namespace covis::sfm {
namespace {

// A keyframe's unassigned keypoints in a grid of cells one search radius (at the top pyramid level) wide.
struct UnassignedGrid {
  std::vector<double> level_radius;  // search radius per pyramid level
  int cell = 0, cols = 0, rows = 0;
  std::vector<std::vector<int>> cells;
};

UnassignedGrid GridOfUnassigned(const Keyframe& kf, const Camera& camera, double radius_px, float scale_factor) {
  const Features& f = kf.features;
  UnassignedGrid g;
  int top_level = 0;
  for (const cv::KeyPoint& k : f.keypoints) top_level = std::max(top_level, k.octave);
  g.level_radius.resize(static_cast<size_t>(top_level) + 1);
  for (size_t l = 0; l < g.level_radius.size(); ++l) g.level_radius[l] = radius_px * std::pow(scale_factor, static_cast<int>(l));
  const double max_radius = g.level_radius.back();
  g.cell = std::max(8, static_cast<int>(std::ceil(max_radius)));
  g.cols = camera.width / g.cell + 1;
  g.rows = camera.height / g.cell + 1;
  g.cells.resize(static_cast<size_t>(g.cols * g.rows));
  for (size_t i = 0; i < f.pixels.size(); ++i) {
    if (kf.point_of[i] >= 0) continue;
    const int cx = std::clamp(static_cast<int>(f.pixels[i].x) / g.cell, 0, g.cols - 1);
    const int cy = std::clamp(static_cast<int>(f.pixels[i].y) / g.cell, 0, g.rows - 1);
    g.cells[cy * g.cols + cx].push_back(static_cast<int>(i));
  }
  return g;
}

// The unassigned keypoint within its level's radius of (u, v) nearest to `descriptor` (Hamming <= max_hamming;
// equal distances: the keypoint nearer (u, v)), or -1; *distance is its descriptor distance.
int ClosestUnassigned(const UnassignedGrid& g, const Features& f, const cv::Mat& descriptor, double u, double v,
                      int max_hamming, int* distance) {
  const int cu = std::clamp(static_cast<int>(u) / g.cell, 0, g.cols - 1), cv_ = std::clamp(static_cast<int>(v) / g.cell, 0, g.rows - 1);
  int best = -1, best_distance = max_hamming + 1;
  double best_offset = 0;
  for (int gy = std::max(0, cv_ - 1); gy <= std::min(g.rows - 1, cv_ + 1); ++gy) {
    for (int gx = std::max(0, cu - 1); gx <= std::min(g.cols - 1, cu + 1); ++gx) {
      for (int i : g.cells[gy * g.cols + gx]) {
        const double r = g.level_radius[std::max(0, f.keypoints[i].octave)];
        const double du = f.pixels[i].x - u, dv = f.pixels[i].y - v;
        if (du * du + dv * dv > r * r) continue;
        const int d = static_cast<int>(cv::norm(descriptor, f.descriptors.row(i), cv::NORM_HAMMING));
        const double offset = du * du + dv * dv;
        if (d < best_distance || (d == best_distance && offset < best_offset)) {
          best_distance = d;
          best_offset = offset;
          best = i;
        }
      }
    }
  }
  *distance = best_distance;
  return best;
}

}  // namespace

int VisualOdometry::FuseLocalPoints(int keyframe) {
  if (options_.fuse_radius_px <= 0) return 0;
  ScopedTimer t(&timer_, Stage::kSelection);
  const Keyframe& kf = map_.keyframes[keyframe];
  const UnassignedGrid grid = GridOfUnassigned(kf, camera_, options_.fuse_radius_px, options_.front_end.scale_factor);
  std::vector<char> considered(map_.points.size(), 0);
  for (int p : kf.point_of) {
    if (p >= 0) considered[p] = 1;
  }
  // Per keypoint: the point that claimed it and at which distance (the closest point wins).
  std::vector<int> claimed_by(kf.features.pixels.size(), -1), claim_distance(kf.features.pixels.size(), 0);
  for (int k = std::max(segment_first_keyframe_, keyframe - options_.local_map_keyframes); k < keyframe; ++k) {
    for (int p : map_.keyframes[k].point_of) {
      if (p < 0 || considered[p] || map_.points[p].bad) continue;
      considered[p] = 1;
      const Eigen::Vector3d x = kf.pose.Apply(map_.points[p].X);
      if (x.z() <= 0) continue;
      const Eigen::Vector2d uv = camera_.Project(x);
      const double u = uv.x(), v = uv.y();
      if (u < 0 || v < 0 || u >= camera_.width || v >= camera_.height) continue;
      int distance = 0;
      const int best = ClosestUnassigned(grid, kf.features, map_.points[p].descriptor, u, v, options_.fuse_max_hamming, &distance);
      if (best < 0) continue;
      if (claimed_by[best] < 0 || distance < claim_distance[best]) {
        claimed_by[best] = p;
        claim_distance[best] = distance;
      }
    }
  }
  int fused = 0;
  for (size_t i = 0; i < claimed_by.size(); ++i) {
    if (claimed_by[i] < 0) continue;
    map_.Observe(claimed_by[i], keyframe, static_cast<int>(i));
    ++fused;
  }
  return fused;
}

}  // namespace covis::sfm
