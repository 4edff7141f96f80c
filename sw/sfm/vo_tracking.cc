// Tracking a frame against the map: guided search of the local map's points, PnP, relocalisation.
#include "sw/sfm/visual_odometry.h"

#include <algorithm>
#include <functional>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "sw/sfm/vo_internal.h"

namespace covis::sfm {
namespace {

using vo_detail::DescriptorRows;
using vo_detail::ReprojectionPx;

Pose FromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Pose p;
  cv::cv2eigen(R, p.R);
  p.t = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return p;
}

// Descriptors of the map points `ids`, one row each, in the layout of `like`.
cv::Mat PointDescriptors(const Map& map, const std::vector<int>& ids, const cv::Mat& like) {
  cv::Mat m(static_cast<int>(ids.size()), like.cols, like.type());
  for (size_t k = 0; k < ids.size(); ++k) map.points[ids[k]].descriptor.copyTo(m.row(static_cast<int>(k)));
  return m;
}

// The image cut into square cells for the guided map-point search.
struct SearchGrid {
  SearchGrid(const Camera& camera, int cell_px)
      : cell(cell_px), cols((camera.width + cell_px - 1) / cell_px), rows((camera.height + cell_px - 1) / cell_px) {}
  int cell, cols, rows;
};

// Rows of `points` per cell of `grid`, by their projection with `pose`; a point behind the camera or projecting
// more than `radius` outside the image is in none.
std::vector<std::vector<int>> BinByProjection(const Map& map, const Camera& camera, const std::vector<int>& points,
                                              const Pose& pose, double radius, const SearchGrid& grid) {
  std::vector<std::vector<int>> queries(static_cast<size_t>(grid.cols * grid.rows));
  for (size_t k = 0; k < points.size(); ++k) {
    const Eigen::Vector3d x = pose.Apply(map.points[points[k]].X);
    if (x.z() <= 0) continue;
    const Eigen::Vector2d uv = camera.Project(x);
    const double u = uv.x(), v = uv.y();
    if (u < -radius || v < -radius || u >= camera.width + radius || v >= camera.height + radius) continue;
    const int cx = std::clamp(static_cast<int>(u) / grid.cell, 0, grid.cols - 1);
    const int cy = std::clamp(static_cast<int>(v) / grid.cell, 0, grid.rows - 1);
    queries[cy * grid.cols + cx].push_back(static_cast<int>(k));
  }
  return queries;
}

// Keypoints within `radius` of cell (cx, cy). Cells on the border also hold points projecting up to `radius`
// outside the image.
std::vector<int> KeypointsNearCell(const Features& features, const Camera& camera, const SearchGrid& grid, int cx, int cy,
                                   double radius) {
  const int cell = grid.cell;
  const double x0 = cx == 0 ? -2 * radius : cx * cell - radius, x1 = cx == grid.cols - 1 ? camera.width + 2 * radius : (cx + 1) * cell + radius;
  const double y0 = cy == 0 ? -2 * radius : cy * cell - radius, y1 = cy == grid.rows - 1 ? camera.height + 2 * radius : (cy + 1) * cell + radius;
  std::vector<int> train;
  for (size_t i = 0; i < features.pixels.size(); ++i) {
    const cv::Point2f& p = features.pixels[i];
    if (p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1) train.push_back(static_cast<int>(i));
  }
  return train;
}

// Projections of the map points `ids` with `pose`; a point behind the camera lands far outside every image.
std::vector<cv::Point2f> ProjectPoints(const Map& map, const Camera& camera, const std::vector<int>& ids, const Pose& pose) {
  std::vector<cv::Point2f> projected(ids.size());
  for (size_t k = 0; k < ids.size(); ++k) {
    const Eigen::Vector3d x = pose.Apply(map.points[ids[k]].X);
    const Eigen::Vector2d uv = x.z() > 0 ? camera.Project(x) : Eigen::Vector2d(-1e9, -1e9);
    projected[k] = cv::Point2f(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
  }
  return projected;
}

}  // namespace

VisualOdometry::Tracked VisualOdometry::TrackFrame(const Frame& frame, const Features& features) {
  Tracked tracked = TrackLocalMap(features);
  if (!tracked.ok) Relocalise(frame, features, &tracked);
  return tracked;
}

// The local map from the constant-velocity prediction: a narrow window, a wide one, then no motion prior at all.
VisualOdometry::Tracked VisualOdometry::TrackLocalMap(const Features& features) {
  Pose predicted = last_pose_;
  if (has_velocity_) predicted = velocity_ * last_pose_;
  Tracked tracked;
  const std::vector<int> local = LocalPoints();
  for (double radius : {options_.search_radius_px, options_.wide_search_radius_px, 0.0}) {
    // radius 0: no motion prior at all
    tracked = TrackWith(features, SearchMap(features, local, radius > 0 ? &predicted : nullptr, radius),
                        radius > 0 ? predicted : last_pose_, radius);
    if (tracked.ok) break;
  }
  return tracked;
}

// The points of the older keyframes of this segment, without a motion prior; *tracked is replaced only when they
// are more than the local map's.
void VisualOdometry::Relocalise(const Frame& frame, const Features& features, Tracked* tracked) {
  const MapSearch wide = SearchMap(features, RelocalisationPoints(), nullptr, 0);
  if (wide.candidates.size() <= LocalPoints().size()) return;
  *tracked = TrackWith(features, wide, last_pose_, 0);
  if (tracked->ok) {
    events_.push_back("frame " + std::to_string(frame.index) + " (" + frame.name + "): relocalised against " +
                      std::to_string(wide.candidates.size()) + " map points (" + std::to_string(tracked->inliers) + " inliers)");
  }
}

std::vector<int> VisualOdometry::LocalPoints() const {
  std::vector<int> ids;
  std::vector<char> seen(map_.points.size(), 0);
  auto add = [&](int p) {
    if (p >= 0 && !seen[p] && !map_.points[p].bad) {
      seen[p] = 1;
      ids.push_back(p);
    }
  };
  for (int p : last_point_of_) add(p);
  const int n = static_cast<int>(map_.keyframes.size());
  for (int k = std::max(segment_first_keyframe_, n - options_.local_map_keyframes); k < n; ++k) {
    for (int p : map_.keyframes[k].point_of) add(p);
  }
  return ids;
}
std::vector<int> VisualOdometry::RelocalisationPoints() const {
  std::vector<int> ids;
  std::vector<char> seen(map_.points.size(), 0);
  const int n = static_cast<int>(map_.keyframes.size());
  for (int k = n - 1; k >= std::max(segment_first_keyframe_, n - options_.relocalisation_keyframes); --k) {
    for (int p : map_.keyframes[k].point_of) {
      if (p >= 0 && !seen[p] && !map_.points[p].bad) {
        seen[p] = 1;
        ids.push_back(p);
      }
    }
  }
  return ids;
}

VisualOdometry::MapSearch VisualOdometry::SearchMap(const Features& features, const std::vector<int>& points,
                                                    const Pose* predicted, double radius) {
  MapSearch s;
  s.candidates = points;
  if (!predicted || radius <= 0) {
    s.knn = Knn(PointDescriptors(map_, points, features.descriptors), features.descriptors);
    return s;
  }
  s.knn.assign(points.size(), {});
  const SearchGrid grid(camera_, options_.search_cell_px);
  std::vector<std::vector<int>> queries;  // rows of `points` per cell
  {
    ScopedTimer t(&timer_, Stage::kSelection);
    queries = BinByProjection(map_, camera_, points, *predicted, radius, grid);
  }
  for (int cy = 0; cy < grid.rows; ++cy) {
    for (int cx = 0; cx < grid.cols; ++cx) {
      const std::vector<int>& q = queries[cy * grid.cols + cx];
      if (q.empty()) continue;
      const std::vector<int> train = KeypointsNearCell(features, camera_, grid, cx, cy, radius);
      if (train.empty()) continue;
      SearchCell(features, points, q, train, &s);
    }
  }
  return s;
}

// k-NN of the map points points[queries[k]] against the keypoints `train`, stored in *search in frame indices.
void VisualOdometry::SearchCell(const Features& features, const std::vector<int>& points, const std::vector<int>& queries,
                                const std::vector<int>& train, MapSearch* search) {
  std::vector<int> qp(queries.size());
  for (size_t k = 0; k < queries.size(); ++k) qp[k] = points[queries[k]];
  auto knn = Knn(PointDescriptors(map_, qp, features.descriptors), DescriptorRows(features.descriptors, train));
  for (size_t k = 0; k < knn.size() && k < queries.size(); ++k) {
    for (cv::DMatch& m : knn[k]) {
      m.queryIdx = queries[k];
      m.trainIdx = train[m.trainIdx];
    }
    search->knn[queries[k]] = std::move(knn[k]);
  }
}

VisualOdometry::Tracked VisualOdometry::TrackWith(const Features& features, const MapSearch& search, const Pose& predicted,
                                                  double radius) {
  std::vector<cv::DMatch> matches;
  {
    ScopedTimer t(&timer_, Stage::kSelection);
    std::function<bool(int, int)> gate;
    std::vector<cv::Point2f> projected;
    if (radius > 0) {
      projected = ProjectPoints(map_, camera_, search.candidates, predicted);
      const float r2 = static_cast<float>(radius * radius);
      // r2 by value: the gate outlives this block (GatedRatioMatch calls it below).
      gate = [&features, &projected, r2](int q, int t) {
        const float dx = features.pixels[t].x - projected[q].x, dy = features.pixels[t].y - projected[q].y;
        return dx * dx + dy * dy <= r2;
      };
    }
    matches = GatedRatioMatch(search.knn, options_.front_end.knn, features.descriptors.rows, gate,
                              radius > 0 ? options_.gated_ratio : options_.front_end.ratio, options_.front_end.max_hamming,
                              &gate_stats_);
  }
  return SolvePose(features, matches, search.candidates);
}

VisualOdometry::Tracked VisualOdometry::SolvePose(const Features& features, const std::vector<cv::DMatch>& matches,
                                                  const std::vector<int>& candidates) {
  ScopedTimer timer(&timer_, Stage::kPnp);
  Tracked out;
  out.matches = static_cast<int>(matches.size());
  out.point_of.assign(features.keypoints.size(), -1);
  if (out.matches < options_.min_tracked) return out;
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> image;
  for (const cv::DMatch& m : matches) {
    const Eigen::Vector3d& X = map_.points[candidates[m.queryIdx]].X;
    object.emplace_back(X.x(), X.y(), X.z());
    image.emplace_back(features.pixels[m.trainIdx].x, features.pixels[m.trainIdx].y);
  }
  const cv::Mat K = camera_.K();
  cv::Mat rvec, tvec, inliers;
  // EPnP inside RANSAC: ITERATIVE without a guess can converge to a mirrored pose (anchors.md); LM refines after.
  const bool found = cv::solvePnPRansac(object, image, K, cv::noArray(), rvec, tvec, false, options_.pnp_iterations,
                                        static_cast<float>(options_.pnp_reprojection_px), 0.999, inliers, cv::SOLVEPNP_EPNP);
  if (!found || inliers.rows < options_.min_tracked) {
    out.inliers = inliers.rows;
    return out;
  }
  std::vector<cv::Point3d> obj_in;
  std::vector<cv::Point2d> img_in;
  for (int i = 0; i < inliers.rows; ++i) {
    obj_in.push_back(object[inliers.at<int>(i)]);
    img_in.push_back(image[inliers.at<int>(i)]);
  }
  cv::solvePnPRefineLM(obj_in, img_in, K, cv::noArray(), rvec, tvec);
  out.pose = FromRvecTvec(rvec, tvec);
  out.inliers = ClassifyMatches(features, matches, candidates, &out);
  out.ok = out.inliers >= options_.min_tracked && out.pose.R.allFinite() && out.pose.t.allFinite();
  return out;
}

// Re-classifies every match against the refined pose tracked->pose: an inlier's keypoint gets its map point in
// tracked->point_of. Returns the number of inliers.
int VisualOdometry::ClassifyMatches(const Features& features, const std::vector<cv::DMatch>& matches,
                                    const std::vector<int>& candidates, Tracked* tracked) const {
  int count = 0;
  for (size_t k = 0; k < matches.size(); ++k) {
    const int p = candidates[matches[k].queryIdx];
    if (ReprojectionPx(camera_, tracked->pose, map_.points[p].X, features.pixels[matches[k].trainIdx]) <= options_.pnp_reprojection_px) {
      tracked->point_of[matches[k].trainIdx] = p;
      ++count;
    }
  }
  return count;
}

}  // namespace covis::sfm
