// Keyframes: when a tracked frame becomes one, what it adds to the map (new points triangulated against the
// previous keyframes), and the local bundle adjustment that follows.
#include "sw/sfm/visual_odometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sw/sfm/vo_internal.h"

namespace covis::sfm {
namespace {

using vo_detail::DescriptorRows;
using vo_detail::ReprojectionPx;

int AssignedKeypoints(const Keyframe& kf) {
  int n = 0;
  for (int p : kf.point_of) n += p >= 0;
  return n;
}

std::vector<int> UnassignedKeypoints(const Keyframe& kf) {
  std::vector<int> ids;
  for (size_t i = 0; i < kf.point_of.size(); ++i)
    if (kf.point_of[i] < 0) ids.push_back(static_cast<int>(i));
  return ids;
}

}  // namespace

// The keyframe rule of VisualOdometryOptions (keyframe_tracked_ratio, keyframe_hard_gap, max_keyframe_gap,
// keyframe_baseline_ratio).
bool VisualOdometry::NeedsKeyframe(int frame_index, const Tracked& tracked) const {
  const int last_kf = static_cast<int>(map_.keyframes.size()) - 1;
  const int gap = frame_index - map_.keyframes[last_kf].frame;
  bool need_kf = tracked.inliers < options_.keyframe_tracked_ratio * last_keyframe_tracked_ || gap >= options_.keyframe_hard_gap;
  if (!need_kf && gap >= options_.max_keyframe_gap) {
    need_kf = options_.keyframe_baseline_ratio <= 0 ||
              BaselineRatio(tracked.pose, map_.keyframes[last_kf].pose, tracked.point_of) >= options_.keyframe_baseline_ratio;
  }
  return need_kf;
}

double VisualOdometry::BaselineRatio(const Pose& pose, const Pose& keyframe, const std::vector<int>& point_of) const {
  std::vector<double> depth;
  for (int p : point_of) {
    if (p >= 0) depth.push_back(pose.Apply(map_.points[p].X).z());
  }
  if (depth.empty()) return std::numeric_limits<double>::infinity();
  std::nth_element(depth.begin(), depth.begin() + depth.size() / 2, depth.end());
  return (pose.Center() - keyframe.Center()).norm() / std::max(1e-9, depth[depth.size() / 2]);
}

void VisualOdometry::InsertKeyframe(const Features& features, const Tracked& tracked, int frame) {
  const int id = AddKeyframe(features, tracked, frame);
  FuseLocalPoints(id);
  CullUnconfirmedPoints(id);
  for (int back = 1; back <= options_.triangulation_keyframes && id - back >= segment_first_keyframe_; ++back) TriangulateWith(id, id - back);
  RunLocalBundleAdjustment();
  // Later frames are compared with everything this keyframe holds, new points included (ORB-SLAM's rule).
  last_keyframe_tracked_ = AssignedKeypoints(map_.keyframes[id]);
  last_point_of_ = map_.keyframes[id].point_of;
}

// The tracked frame as a keyframe observing the map points it tracked; returns its id.
int VisualOdometry::AddKeyframe(const Features& features, const Tracked& tracked, int frame) {
  Keyframe kf{frames_[frame].index, tracked.pose, features, std::vector<int>(features.keypoints.size(), -1)};
  map_.keyframes.push_back(std::move(kf));
  const int id = static_cast<int>(map_.keyframes.size()) - 1;
  for (size_t i = 0; i < tracked.point_of.size(); ++i) {
    const int p = tracked.point_of[i];
    if (p < 0) continue;
    // A point already seen by this keyframe (two keypoints on one point) keeps its first observation.
    const auto& obs = map_.points[p].observations;
    if (std::any_of(obs.begin(), obs.end(), [&](const Observation& o) { return o.keyframe == id; })) continue;
    map_.Observe(p, id, static_cast<int>(i));
  }
  return id;
}

// New map points from the keypoints that neither keyframe has assigned yet; returns how many were created.
int VisualOdometry::TriangulateWith(int new_kf, int old_kf) {
  const std::vector<int> new_keypoints = UnassignedKeypoints(map_.keyframes[new_kf]);
  const std::vector<int> old_keypoints = UnassignedKeypoints(map_.keyframes[old_kf]);
  if (new_keypoints.empty() || old_keypoints.empty()) return 0;
  const std::vector<cv::DMatch> matches = MatchAlongEpipolarLines(new_kf, old_kf, new_keypoints, old_keypoints);
  return AddTriangulatedPoints(new_kf, old_kf, new_keypoints, old_keypoints, matches);
}

// Matches of keypoints of new_kf (query) to keypoints of old_kf (train), as indices into the two lists.
std::vector<cv::DMatch> VisualOdometry::MatchAlongEpipolarLines(int new_kf, int old_kf, const std::vector<int>& new_keypoints,
                                                                const std::vector<int>& old_keypoints) {
  const Keyframe& a = map_.keyframes[new_kf];
  const Keyframe& b = map_.keyframes[old_kf];
  const cv::Mat train = DescriptorRows(b.features.descriptors, old_keypoints);
  const auto knn = Knn(DescriptorRows(a.features.descriptors, new_keypoints), train);
  ScopedTimer t(&timer_, Stage::kSelection);
  // x_a^T E x_b = 0 with E from the two poses: only pairs within 2 px of the epipolar line may match.
  const Eigen::Matrix3d E = geometry::EssentialFromPoses(b.pose.Matrix(), a.pose.Matrix());
  std::vector<Eigen::Vector3d> lines(new_keypoints.size());
  for (size_t i = 0; i < new_keypoints.size(); ++i) {
    const Eigen::Vector3d l = E.transpose() * a.features.normalized[new_keypoints[i]].homogeneous();  // line in image b
    lines[i] = l / std::max(1e-12, std::hypot(l.x(), l.y()));
  }
  const double thr = 2.0 / camera_.fx;
  auto gate = [&](int q, int t) { return std::abs(lines[q].dot(b.features.normalized[old_keypoints[t]].homogeneous())) < thr; };
  return GatedRatioMatch(knn, options_.front_end.knn, train.rows, gate, options_.gated_ratio, options_.front_end.max_hamming,
                         &gate_stats_);
}

// Triangulates the matches (indices into the two keypoint lists) and keeps the points with enough parallax that
// reproject within 2 px x pyramid scale in both keyframes; returns how many were created.
int VisualOdometry::AddTriangulatedPoints(int new_kf, int old_kf, const std::vector<int>& new_keypoints,
                                          const std::vector<int>& old_keypoints,
                                          const std::vector<cv::DMatch>& matches) {
  ScopedTimer t(&timer_, Stage::kTriangulation);
  const Keyframe& a = map_.keyframes[new_kf];
  const Keyframe& b = map_.keyframes[old_kf];
  std::vector<Eigen::Vector2d> xa, xb;
  for (const cv::DMatch& m : matches) {
    xa.push_back(a.features.normalized[new_keypoints[m.queryIdx]]);
    xb.push_back(b.features.normalized[old_keypoints[m.trainIdx]]);
  }
  const std::vector<Eigen::Vector3d> X =
      geometry::Triangulate(a.pose.Matrix(), b.pose.Matrix(), xa, xb, options_.mapping_triangulation);
  const Eigen::Vector3d ca = a.pose.Center(), cb = b.pose.Center();
  // A keyframe that tracks few map points (a sharp turn renews the view faster than 1-deg points appear) takes
  // lower-parallax points, as the initial map does, rather than starve until tracking is lost.
  const double min_parallax =
      AssignedKeypoints(a) < options_.starving_keyframe_points ? options_.init_min_parallax_deg : options_.min_parallax_deg;
  int created = 0;
  for (size_t k = 0; k < matches.size(); ++k) {
    if (!X[k].allFinite()) continue;
    const int ia = new_keypoints[matches[k].queryIdx], ib = old_keypoints[matches[k].trainIdx];
    if (geometry::ParallaxAngle(X[k], ca, cb) * 180.0 / M_PI < min_parallax) continue;
    const double sa = std::pow(options_.front_end.scale_factor, a.features.keypoints[ia].octave);
    const double sb = std::pow(options_.front_end.scale_factor, b.features.keypoints[ib].octave);
    if (ReprojectionPx(camera_, a.pose, X[k], a.features.pixels[ia]) > 2.0 * sa ||
        ReprojectionPx(camera_, b.pose, X[k], b.features.pixels[ib]) > 2.0 * sb) {
      continue;
    }
    const int p = map_.AddPoint(X[k]);
    map_.Observe(p, old_kf, ib);
    map_.Observe(p, new_kf, ia);
    ++created;
  }
  return created;
}

void VisualOdometry::RunLocalBundleAdjustment() {
  ScopedTimer t(&timer_, Stage::kBundleAdjustment);
  const int n = static_cast<int>(map_.keyframes.size());
  std::vector<int> window;
  for (int k = std::max(segment_first_keyframe_, n - options_.window_keyframes); k < n; ++k) window.push_back(k);
  LocalBundleAdjust(&map_, window, camera_, options_.bundle_adjustment, options_.front_end.scale_factor);
}

}  // namespace covis::sfm
