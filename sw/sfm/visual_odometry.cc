#include "sw/sfm/visual_odometry.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis::sfm {
namespace {

using Clock = ProcessCpuClock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
double WallSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

Pose FromRvecTvec(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Pose p;
  cv::cv2eigen(R, p.R);
  p.t = Eigen::Vector3d(tvec.at<double>(0), tvec.at<double>(1), tvec.at<double>(2));
  return p;
}


double ReprojectionPx(const Camera& cam, const Pose& pose, const Eigen::Vector3d& X, const cv::Point2f& px) {
  const Eigen::Vector3d p = pose.Apply(X);
  if (p.z() <= 0) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d uv = cam.Project(p);
  return std::hypot(uv.x() - px.x, uv.y() - px.y);
}

}  // namespace

void VisualOdometryOptions::Check() const {
  front_end.Check();
  two_view.Check();
  bundle_adjustment.Check();
  if (!(search_radius_px > 0 && wide_search_radius_px >= search_radius_px)) throw InputError("sfm: search radii must be positive, wide >= narrow");
  if (min_tracked < 6) throw InputError("sfm: min_tracked must be >= 6 (PnP needs more than the minimal set)");
  if (!(pnp_reprojection_px > 0) || pnp_iterations < 10) throw InputError("sfm: bad PnP RANSAC parameters");
  if (local_map_keyframes < 1 || window_keyframes < 2) throw InputError("sfm: local map needs >= 1 keyframe, BA window >= 2");
  if (max_keyframe_gap < 1 || keyframe_hard_gap < max_keyframe_gap) {
    throw InputError("sfm: need 1 <= max_keyframe_gap <= keyframe_hard_gap");
  }
  if (!(keyframe_baseline_ratio >= 0)) throw InputError("sfm: keyframe_baseline_ratio must be >= 0");
  if (!(keyframe_tracked_ratio > 0 && keyframe_tracked_ratio < 1)) throw InputError("sfm: keyframe_tracked_ratio must be in (0,1)");
  if (!(min_parallax_deg >= 0) || !(init_min_parallax_deg >= 0)) {
    throw InputError("sfm: min_parallax_deg and init_min_parallax_deg must be >= 0");
  }
  if (starving_keyframe_points < 0) throw InputError("sfm: starving_keyframe_points must be >= 0");
  if (cull_unconfirmed_after < 0) throw InputError("sfm: cull_unconfirmed_after must be >= 0 (0 = never)");
  if (max_init_frames < 2 || max_lost_frames < 0) throw InputError("sfm: bad max_init_frames / max_lost_frames");
  if (relocalisation_keyframes < 1) throw InputError("sfm: relocalisation_keyframes must be >= 1");
  if (triangulation_keyframes < 1) throw InputError("sfm: triangulation_keyframes must be >= 1");
  if (search_cell_px < 16) throw InputError("sfm: search_cell_px must be >= 16");
  if (!(gated_ratio > 0 && gated_ratio <= 1)) throw InputError("sfm: gated_ratio must be in (0,1]");
  if (!(fuse_radius_px >= 0) || fuse_max_hamming < 0) throw InputError("sfm: fuse_radius_px and fuse_max_hamming must be >= 0");
}

const char* ToString(FrameStatus status) {
  switch (status) {
    case FrameStatus::kInitialising: return "initialising";
    case FrameStatus::kTracked: return "tracked";
    case FrameStatus::kLost: return "lost";
  }
  return "?";
}

VisualOdometry::VisualOdometry(const Camera& camera, const VisualOdometryOptions& options)
    : camera_(camera), options_(options) {
  camera_.Check();
  options_.Check();
  front_end_ = options_.front_end_factory ? options_.front_end_factory(options_.front_end) : CreateFrontEnd(options_.front_end);
  if (!front_end_.detector || !front_end_.matcher) throw InputError("sfm: the front-end factory returned no detector/matcher");
}

Features VisualOdometry::Detect(const cv::Mat& gray) {
  ScopedTimer t(&timer_, Stage::kDetection);
  Features f;
  const auto t0 = Clock::now();
  front_end_.detector->detectAndCompute(gray, cv::noArray(), f.keypoints, f.descriptors);
  timer_.AddAccel(Stage::kDetection, front_end_.detector_run ? front_end_.detector_run() : AccelRunStats{}, Since(t0));
  std::vector<cv::Point2f> raw(f.keypoints.size());
  for (size_t i = 0; i < raw.size(); ++i) raw[i] = f.keypoints[i].pt;
  f.pixels = camera_.Undistort(raw);
  f.normalized.resize(f.pixels.size());
  for (size_t i = 0; i < f.pixels.size(); ++i) f.normalized[i] = camera_.Normalize(f.pixels[i]);
  return f;
}

std::vector<std::vector<cv::DMatch>> VisualOdometry::Knn(const cv::Mat& query, const cv::Mat& train) {
  double host = 0, fabric = 0;
  auto knn = KnnMatch(front_end_, query, train, options_.front_end.knn, &host, &fabric);
  timer_.Add(Stage::kMatching, host);
  if (!query.empty() && !train.empty()) {
    timer_.AddAccel(Stage::kMatching, front_end_.matcher_run ? front_end_.matcher_run() : AccelRunStats{}, host);
  }
  return knn;
}

FrameStatus VisualOdometry::Process(const Frame& frame) {
  CheckGray8(frame.gray, frame.name.c_str());
  if (camera_.width == 0) {
    camera_.width = frame.gray.cols;
    camera_.height = frame.gray.rows;
  } else if (frame.gray.cols != camera_.width || frame.gray.rows != camera_.height) {
    throw InputError("frame " + frame.name + " is " + std::to_string(frame.gray.cols) + "x" + std::to_string(frame.gray.rows) +
                     " but the sequence/calibration is " + std::to_string(camera_.width) + "x" + std::to_string(camera_.height));
  }
  const auto start = Clock::now();
  const auto wall_start = std::chrono::steady_clock::now();
  FrameResult result;
  result.index = frame.index;
  result.stamp = frame.stamp;
  result.name = frame.name;
  result.segment = segment_;
  Features features = Detect(frame.gray);
  last_frame_point_of_.assign(features.keypoints.size(), -1);
  auto finish = [&](FrameStatus status) {
    timer_.EndFrame(Since(start), WallSince(wall_start));
    last_features_ = std::move(features);
    return status;
  };

  if (failed_) {
    result.status = FrameStatus::kLost;
    frames_.push_back(result);
    return finish(result.status);
  }
  if (!initialised_) {
    frames_.push_back(result);
    if (TryInitialise(features, static_cast<int>(frames_.size()) - 1)) return finish(frames_.back().status);
    int waited = 0;
    for (const FrameResult& f : frames_) waited += f.segment == segment_ && f.status != FrameStatus::kTracked;
    if (waited >= options_.max_init_frames) {
      failed_ = true;
      events_.push_back("initialisation failed: no usable two-view geometry in " + std::to_string(waited) + " frames");
    }
    // A frame waiting for a re-initialisation has no pose: it counts as lost, like the frames before it.
    if (segment_ > 0) frames_.back().status = FrameStatus::kLost;
    return finish(frames_.back().status);
  }

  Pose predicted = last_pose_;
  if (has_velocity_) predicted = velocity_ * last_pose_;
  Tracked tracked;
  {
    const std::vector<int> local = LocalPoints();
    for (double radius : {options_.search_radius_px, options_.wide_search_radius_px, 0.0}) {
      // radius 0: no motion prior at all
      tracked = TrackWith(features, SearchMap(features, local, radius > 0 ? &predicted : nullptr, radius),
                          radius > 0 ? predicted : last_pose_, radius);
      if (tracked.ok) break;
    }
  }
  if (!tracked.ok) {
    // Relocalisation: the points of the older keyframes of this segment, without a motion prior.
    const MapSearch wide = SearchMap(features, RelocalisationPoints(), nullptr, 0);
    if (wide.candidates.size() > LocalPoints().size()) {
      tracked = TrackWith(features, wide, last_pose_, 0);
      if (tracked.ok) {
        events_.push_back("frame " + std::to_string(frame.index) + " (" + frame.name + "): relocalised against " +
                          std::to_string(wide.candidates.size()) + " map points (" + std::to_string(tracked.inliers) + " inliers)");
      }
    }
  }
  result.matches = tracked.matches;
  result.inliers = tracked.inliers;
  if (!tracked.ok) {
    result.status = FrameStatus::kLost;
    ++lost_run_;
    events_.push_back("frame " + std::to_string(frame.index) + " (" + frame.name + "): tracking lost (" +
                      std::to_string(tracked.inliers) + " PnP inliers of " + std::to_string(tracked.matches) + " matches)");
    frames_.push_back(result);
    if (lost_run_ > options_.max_lost_frames) {
      if (options_.reinitialise) {
        StartNewSegment(frame.index);
      } else {
        failed_ = true;
        events_.push_back("stopped: lost for more than " + std::to_string(options_.max_lost_frames) + " frames in a row");
      }
    }
    return finish(result.status);
  }
  lost_run_ = 0;
  {
    ScopedTimer t(&timer_, Stage::kEgoMotion);
    velocity_ = tracked.pose * last_pose_.Inverse();
    has_velocity_ = true;
    last_pose_ = tracked.pose;
    last_point_of_ = tracked.point_of;
    last_frame_point_of_ = tracked.point_of;
    anchor_frame_index_ = frame.index;
  }
  result.status = FrameStatus::kTracked;
  result.pose = tracked.pose;
  const int last_kf = static_cast<int>(map_.keyframes.size()) - 1;
  const int gap = frame.index - map_.keyframes[last_kf].frame;
  bool need_kf = tracked.inliers < options_.keyframe_tracked_ratio * last_keyframe_tracked_ || gap >= options_.keyframe_hard_gap;
  if (!need_kf && gap >= options_.max_keyframe_gap) {
    need_kf = options_.keyframe_baseline_ratio <= 0 ||
              BaselineRatio(tracked.pose, map_.keyframes[last_kf].pose, tracked.point_of) >= options_.keyframe_baseline_ratio;
  }
  frames_.push_back(result);
  if (need_kf) {
    InsertKeyframe(features, tracked, static_cast<int>(frames_.size()) - 1);
    frames_.back().keyframe = true;
    frames_.back().pose = map_.keyframes.back().pose;
    // The BA moved the newest keyframe; the motion model follows it.
    last_pose_ = map_.keyframes.back().pose;
  }
  {
    ScopedTimer t(&timer_, Stage::kEgoMotion);
    FrameResult& r = frames_.back();
    r.reference_keyframe = static_cast<int>(map_.keyframes.size()) - 1;
    r.relative = r.pose * map_.keyframes[r.reference_keyframe].pose.Inverse();
  }
  return finish(FrameStatus::kTracked);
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

void VisualOdometry::StartNewSegment(int frame_index) {
  // The old map is kept (outputs, PLY) but no longer searched or adjusted. The new segment is anchored to the last
  // tracked pose advanced by the last motion, with the last per-frame translation as its scale: an approximation
  // (a monocular map cannot recover the scale across a gap), which the event says.
  anchor_pose_ = last_pose_;
  anchor_velocity_ = velocity_;
  has_anchor_ = true;
  ++segment_;
  segment_first_keyframe_ = static_cast<int>(map_.keyframes.size());
  initialised_ = false;
  pending_.clear();
  skipped_.clear();
  has_velocity_ = false;
  lost_run_ = 0;
  last_point_of_.clear();
  events_.push_back("frame " + std::to_string(frame_index) + ": map lost for more than " + std::to_string(options_.max_lost_frames) +
                    " frames, re-initialising (segment " + std::to_string(segment_) + ")");
}

bool VisualOdometry::TryInitialise(const Features& features, int frame) {
  pending_.push_back({frame, features});
  if (pending_.size() < 2) return false;
  // Try (reference, current); a degenerate pair steps back to (previous, current), the seed's rule; a too-small
  // baseline just waits for the next frame with the same reference.
  for (int attempt = 0; attempt < 2; ++attempt) {
    const size_t ref_index = attempt == 0 ? 0 : pending_.size() - 2;
    if (attempt == 1 && ref_index == 0) break;
    const Pending& ref = pending_[ref_index];
    std::vector<cv::DMatch> matches;
    {
      const auto knn = Knn(ref.features.descriptors, features.descriptors);
      ScopedTimer t(&timer_, Stage::kSelection);
      matches = GatedRatioMatch(knn, options_.front_end.knn, features.descriptors.rows, nullptr, options_.front_end.ratio,
                                options_.front_end.max_hamming, &gate_stats_);
    }
    std::vector<Eigen::Vector2d> x0, x1;
    for (const cv::DMatch& m : matches) {
      x0.push_back(ref.features.normalized[m.queryIdx]);
      x1.push_back(features.normalized[m.trainIdx]);
    }
    const geometry::TwoViewResult tv = geometry::EstimateTwoView(x0, x1, camera_.fx, options_.two_view);
    timer_.Add(Stage::kEssential, tv.essential_seconds);
    timer_.Add(Stage::kTriangulation, tv.triangulation_seconds);
    std::ostringstream msg;
    msg << "init frames " << frames_[ref.frame].index << "-" << frames_[frame].index << ": " << matches.size() << " matches, "
        << tv.essential_inliers << " epipolar inliers, " << tv.inliers << " triangulated, parallax median " << tv.median_parallax_deg << " / rank-" << options_.two_view.parallax_rank
        << " " << tv.ranked_parallax_deg << " deg, rotation-free flow " << tv.rotation_free_flow_px << " px ("
        << tv.flow_to_parallax << " of the parallax): " << geometry::ToString(tv.status);
    events_.push_back(msg.str());
    if (tv.status == geometry::TwoViewStatus::kSmallBaseline) return false;
    if (tv.status != geometry::TwoViewStatus::kOk) {
      if (attempt == 1 || pending_.size() == 2) {
        // Nothing older to fall back on: restart from the current frame.
        Pending last = pending_.back();
        pending_.pop_back();
        for (Pending& p : pending_) skipped_.push_back(std::move(p));
        if (static_cast<int>(skipped_.size()) > options_.max_init_frames) skipped_.erase(skipped_.begin());
        pending_.clear();
        pending_.push_back(std::move(last));
        return false;
      }
      continue;
    }
    const int b = static_cast<int>(map_.keyframes.size());  // first keyframe of the new segment
    // Two keyframes: the reference at the origin, the current one at unit baseline; a re-initialisation then maps
    // this frame onto the anchor (see StartNewSegment).
    Pose p0, p1{tv.R, tv.t};
    if (has_anchor_) {
      const int gap0 = frames_[ref.frame].index - anchor_frame_index_;
      const int gap1 = frames_[frame].index - frames_[ref.frame].index;
      Pose a = anchor_pose_;
      for (int i = 0; i < gap0; ++i) a = anchor_velocity_ * a;
      const double s = std::max(1e-6, anchor_velocity_.t.norm() * gap1);
      const Eigen::Vector3d ca = a.Center();
      p0 = a;
      p1 = Pose{tv.R * a.R, -tv.R * a.R * ca + s * tv.t};
    }
    const size_t points_before = map_.points.size();
    Keyframe k0{frames_[ref.frame].index, p0, ref.features, std::vector<int>(ref.features.keypoints.size(), -1)};
    Keyframe k1{frames_[frame].index, p1, features, std::vector<int>(features.keypoints.size(), -1)};
    map_.keyframes.push_back(std::move(k0));
    map_.keyframes.push_back(std::move(k1));
    const Eigen::Vector3d c0 = map_.keyframes[b].pose.Center(), c1 = map_.keyframes[b + 1].pose.Center();
    const double scale = (c1 - c0).norm();
    int created = 0;
    for (size_t i = 0; i < matches.size(); ++i) {
      if (!tv.inlier[i]) continue;
      // tv.points are in the reference camera's frame at unit baseline.
      const Eigen::Vector3d X = map_.keyframes[b].pose.R.transpose() * (scale * tv.points[i]) + c0;
      if (geometry::ParallaxAngle(X, c0, c1) * 180.0 / M_PI < options_.init_min_parallax_deg) continue;
      if (ReprojectionPx(camera_, map_.keyframes[b].pose, X, ref.features.pixels[matches[i].queryIdx]) > 2 * options_.pnp_reprojection_px ||
          ReprojectionPx(camera_, map_.keyframes[b + 1].pose, X, features.pixels[matches[i].trainIdx]) > 2 * options_.pnp_reprojection_px) {
        continue;
      }
      const int p = map_.AddPoint(X);
      map_.Observe(p, b, matches[i].queryIdx);
      map_.Observe(p, b + 1, matches[i].trainIdx);
      ++created;
    }
    if (created < options_.two_view.min_inliers) {
      events_.push_back("init rejected: only " + std::to_string(created) + " well-conditioned points");
      map_.keyframes.resize(b);
      map_.points.resize(points_before);
      return false;
    }
    segment_first_keyframe_ = b;
    RunLocalBundleAdjustment();
    initialised_ = true;
    // Frames between reference and current were never posed: track them against the new map now.
    FrameResult& r0 = frames_[ref.frame];
    r0.status = FrameStatus::kTracked;
    r0.keyframe = true;
    r0.pose = map_.keyframes[b].pose;
    r0.reference_keyframe = b;
    r0.segment = segment_;
    const Pose rel1 = map_.keyframes[b + 1].pose * map_.keyframes[b].pose.Inverse();
    for (size_t k = ref_index + 1; k + 1 < pending_.size(); ++k) {
      const double a = static_cast<double>(k - ref_index) / static_cast<double>(pending_.size() - 1 - ref_index);
      Pose step;
      step.t = a * rel1.t;
      step.R = Eigen::Quaterniond::Identity().slerp(a, Eigen::Quaterniond(rel1.R)).toRotationMatrix();
      const Pose guess = step * map_.keyframes[b].pose;
      Tracked t = TrackWith(pending_[k].features,
                            SearchMap(pending_[k].features, LocalPoints(), &guess, options_.wide_search_radius_px), guess,
                            options_.wide_search_radius_px);
      FrameResult& r = frames_[pending_[k].frame];
      if (t.ok) {
        r.status = FrameStatus::kTracked;
        r.pose = t.pose;
        r.reference_keyframe = b + 1;
        r.relative = t.pose * map_.keyframes[b + 1].pose.Inverse();
        r.inliers = t.inliers;
        r.matches = t.matches;
        r.segment = segment_;
      }
    }
    // Frames before the reference (dropped as degenerate pairs) are posed against the map, nearest first.
    for (auto it = skipped_.rbegin(); it != skipped_.rend(); ++it) {
      const Pose guess = map_.keyframes[b].pose;
      Tracked t = TrackWith(it->features, SearchMap(it->features, LocalPoints(), &guess, options_.wide_search_radius_px), guess,
                            options_.wide_search_radius_px);
      if (!t.ok) t = TrackWith(it->features, SearchMap(it->features, LocalPoints(), nullptr, 0), guess, 0);
      FrameResult& r = frames_[it->frame];
      if (!t.ok) break;  // older ones overlap the map even less
      r.status = FrameStatus::kTracked;
      r.pose = t.pose;
      r.reference_keyframe = b;
      r.relative = t.pose * map_.keyframes[b].pose.Inverse();
      r.inliers = t.inliers;
      r.matches = t.matches;
      r.segment = segment_;
    }
    skipped_.clear();
    FrameResult& cur = frames_[frame];
    cur.status = FrameStatus::kTracked;
    cur.keyframe = true;
    cur.pose = map_.keyframes[b + 1].pose;
    cur.reference_keyframe = b + 1;
    cur.inliers = created;
    cur.segment = segment_;
    last_pose_ = cur.pose;
    // Constant velocity per frame from the initial pair.
    const double steps = static_cast<double>(pending_.size() - 1 - ref_index);
    const Pose rel = map_.keyframes[b + 1].pose * map_.keyframes[b].pose.Inverse();
    const Eigen::AngleAxisd aa(rel.R);
    velocity_.R = Eigen::AngleAxisd(aa.angle() / steps, aa.axis()).toRotationMatrix();
    velocity_.t = rel.t / steps;
    has_velocity_ = true;
    last_point_of_ = map_.keyframes[b + 1].point_of;
    last_frame_point_of_ = last_point_of_;
    last_keyframe_tracked_ = created;
    anchor_frame_index_ = frames_[frame].index;
    events_.push_back((segment_ > 0 ? "re-initialised on frames " : "initialised on frames ") + std::to_string(frames_[ref.frame].index) +
                      "-" + std::to_string(frames_[frame].index) + " with " + std::to_string(created) + " points" +
                      (segment_ > 0 ? " (pose and scale carried over from the last tracked frame by constant motion: approximate)" : ""));
    pending_.clear();
    return true;
  }
  return false;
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
  const cv::Mat& desc = features.descriptors;
  auto rows_of = [&](const cv::Mat& from, const std::vector<int>& ids, bool map_points) {
    cv::Mat m(static_cast<int>(ids.size()), desc.cols, desc.type());
    for (size_t k = 0; k < ids.size(); ++k) {
      (map_points ? map_.points[ids[k]].descriptor : from.row(ids[k])).copyTo(m.row(static_cast<int>(k)));
    }
    return m;
  };
  if (!predicted || radius <= 0) {
    std::vector<int> all(points.size());
    for (size_t k = 0; k < all.size(); ++k) all[k] = points[k];
    s.knn = Knn(rows_of(desc, all, true), desc);
    return s;
  }
  s.knn.assign(points.size(), {});
  const int cell = options_.search_cell_px;
  const int cols = (camera_.width + cell - 1) / cell, rows = (camera_.height + cell - 1) / cell;
  std::vector<std::vector<int>> queries(static_cast<size_t>(cols * rows));  // rows of `points` per cell
  {
    ScopedTimer t(&timer_, Stage::kSelection);
    for (size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector3d x = predicted->Apply(map_.points[points[k]].X);
      if (x.z() <= 0) continue;
      const Eigen::Vector2d uv = camera_.Project(x);
      const double u = uv.x(), v = uv.y();
      if (u < -radius || v < -radius || u >= camera_.width + radius || v >= camera_.height + radius) continue;
      const int cx = std::clamp(static_cast<int>(u) / cell, 0, cols - 1), cy = std::clamp(static_cast<int>(v) / cell, 0, rows - 1);
      queries[cy * cols + cx].push_back(static_cast<int>(k));
    }
  }
  for (int cy = 0; cy < rows; ++cy) {
    for (int cx = 0; cx < cols; ++cx) {
      const std::vector<int>& q = queries[cy * cols + cx];
      if (q.empty()) continue;
      // Cells on the border also hold points projecting up to `radius` outside the image.
      const double x0 = cx == 0 ? -2 * radius : cx * cell - radius, x1 = cx == cols - 1 ? camera_.width + 2 * radius : (cx + 1) * cell + radius;
      const double y0 = cy == 0 ? -2 * radius : cy * cell - radius, y1 = cy == rows - 1 ? camera_.height + 2 * radius : (cy + 1) * cell + radius;
      std::vector<int> train;
      for (size_t i = 0; i < features.pixels.size(); ++i) {
        const cv::Point2f& p = features.pixels[i];
        if (p.x >= x0 && p.x < x1 && p.y >= y0 && p.y < y1) train.push_back(static_cast<int>(i));
      }
      if (train.empty()) continue;
      std::vector<int> qp(q.size());
      for (size_t k = 0; k < q.size(); ++k) qp[k] = points[q[k]];
      auto knn = Knn(rows_of(desc, qp, true), rows_of(desc, train, false));
      for (size_t k = 0; k < knn.size() && k < q.size(); ++k) {
        for (cv::DMatch& m : knn[k]) {
          m.queryIdx = q[k];
          m.trainIdx = train[m.trainIdx];
        }
        s.knn[q[k]] = std::move(knn[k]);
      }
    }
  }
  return s;
}

VisualOdometry::Tracked VisualOdometry::TrackWith(const Features& features, const MapSearch& search, const Pose& predicted,
                                                  double radius) {
  std::vector<cv::DMatch> matches;
  {
    ScopedTimer t(&timer_, Stage::kSelection);
    std::function<bool(int, int)> gate;
    std::vector<cv::Point2f> projected;
    if (radius > 0) {
      projected.resize(search.candidates.size());
      for (size_t k = 0; k < search.candidates.size(); ++k) {
        const Eigen::Vector3d x = predicted.Apply(map_.points[search.candidates[k]].X);
        const Eigen::Vector2d uv = x.z() > 0 ? camera_.Project(x) : Eigen::Vector2d(-1e9, -1e9);
        projected[k] = cv::Point2f(static_cast<float>(uv.x()), static_cast<float>(uv.y()));
      }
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
  // Re-classify every match against the refined pose.
  int count = 0;
  for (size_t k = 0; k < matches.size(); ++k) {
    const int p = candidates[matches[k].queryIdx];
    if (ReprojectionPx(camera_, out.pose, map_.points[p].X, features.pixels[matches[k].trainIdx]) <= options_.pnp_reprojection_px) {
      out.point_of[matches[k].trainIdx] = p;
      ++count;
    }
  }
  out.inliers = count;
  out.ok = count >= options_.min_tracked && out.pose.R.allFinite() && out.pose.t.allFinite();
  return out;
}

void VisualOdometry::InsertKeyframe(const Features& features, const Tracked& tracked, int frame) {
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
  FuseLocalPoints(id);
  CullUnconfirmedPoints(id);
  for (int back = 1; back <= options_.triangulation_keyframes && id - back >= segment_first_keyframe_; ++back) TriangulateWith(id, id - back);
  RunLocalBundleAdjustment();
  // Later frames are compared with everything this keyframe holds, new points included (ORB-SLAM's rule).
  int tracked_now = 0;
  for (int p : map_.keyframes[id].point_of) tracked_now += p >= 0;
  last_keyframe_tracked_ = tracked_now;
  last_point_of_ = map_.keyframes[id].point_of;
}

int VisualOdometry::FuseLocalPoints(int keyframe) {
  if (options_.fuse_radius_px <= 0) return 0;
  ScopedTimer t(&timer_, Stage::kSelection);
  Keyframe& kf = map_.keyframes[keyframe];
  const Features& f = kf.features;
  // The keyframe's unassigned keypoints in a grid of cells one search radius (at the top level) wide.
  int top_level = 0;
  for (const cv::KeyPoint& k : f.keypoints) top_level = std::max(top_level, k.octave);
  std::vector<double> level_radius(static_cast<size_t>(top_level) + 1);
  for (size_t l = 0; l < level_radius.size(); ++l) {
    level_radius[l] = options_.fuse_radius_px * std::pow(options_.front_end.scale_factor, static_cast<int>(l));
  }
  const double max_radius = level_radius.back();
  const int cell = std::max(8, static_cast<int>(std::ceil(max_radius)));
  const int cols = camera_.width / cell + 1, rows = camera_.height / cell + 1;
  std::vector<std::vector<int>> grid(static_cast<size_t>(cols * rows));
  auto cell_of = [&](double x, double y) {
    return std::clamp(static_cast<int>(y) / cell, 0, rows - 1) * cols + std::clamp(static_cast<int>(x) / cell, 0, cols - 1);
  };
  for (size_t i = 0; i < f.pixels.size(); ++i) {
    if (kf.point_of[i] < 0) grid[cell_of(f.pixels[i].x, f.pixels[i].y)].push_back(static_cast<int>(i));
  }
  std::vector<char> considered(map_.points.size(), 0);
  for (int p : kf.point_of) {
    if (p >= 0) considered[p] = 1;
  }
  // Per keypoint: the point that claimed it and at which distance (the closest point wins).
  std::vector<int> claimed_by(f.pixels.size(), -1), claim_distance(f.pixels.size(), 0);
  for (int k = std::max(segment_first_keyframe_, keyframe - options_.local_map_keyframes); k < keyframe; ++k) {
    for (int p : map_.keyframes[k].point_of) {
      if (p < 0 || considered[p] || map_.points[p].bad) continue;
      considered[p] = 1;
      const Eigen::Vector3d x = kf.pose.Apply(map_.points[p].X);
      if (x.z() <= 0) continue;
      const Eigen::Vector2d uv = camera_.Project(x);
      const double u = uv.x(), v = uv.y();
      if (u < 0 || v < 0 || u >= camera_.width || v >= camera_.height) continue;
      const int cu = std::clamp(static_cast<int>(u) / cell, 0, cols - 1), cv_ = std::clamp(static_cast<int>(v) / cell, 0, rows - 1);
      int best = -1, best_distance = options_.fuse_max_hamming + 1;
      double best_offset = 0;  // equal descriptor distances: the keypoint nearer the projection
      for (int gy = std::max(0, cv_ - 1); gy <= std::min(rows - 1, cv_ + 1); ++gy) {
        for (int gx = std::max(0, cu - 1); gx <= std::min(cols - 1, cu + 1); ++gx) {
          for (int i : grid[gy * cols + gx]) {
            const double r = level_radius[std::max(0, f.keypoints[i].octave)];
            const double du = f.pixels[i].x - u, dv = f.pixels[i].y - v;
            if (du * du + dv * dv > r * r) continue;
            const int d = static_cast<int>(cv::norm(map_.points[p].descriptor, f.descriptors.row(i), cv::NORM_HAMMING));
            const double offset = du * du + dv * dv;
            if (d < best_distance || (d == best_distance && offset < best_offset)) {
              best_distance = d;
              best_offset = offset;
              best = i;
            }
          }
        }
      }
      if (best < 0) continue;
      if (claimed_by[best] < 0 || best_distance < claim_distance[best]) {
        claimed_by[best] = p;
        claim_distance[best] = best_distance;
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

int VisualOdometry::CullUnconfirmedPoints(int keyframe) {
  const int created_at = keyframe - options_.cull_unconfirmed_after;
  // The initial map is not culled: the keyframes right after it are what all later structure is built from.
  if (options_.cull_unconfirmed_after <= 0 || created_at <= segment_first_keyframe_) return 0;
  int culled = 0;
  for (int p : map_.keyframes[created_at].point_of) {
    if (p < 0) continue;
    MapPoint& mp = map_.points[p];
    // Created at `created_at` = its second (newer) view is that keyframe; nothing has observed it since.
    if (mp.bad || mp.observations.size() != 2 || mp.observations[1].keyframe != created_at) continue;
    for (const Observation& o : mp.observations) map_.keyframes[o.keyframe].point_of[o.keypoint] = -1;
    mp.observations.clear();
    mp.bad = true;
    ++culled;
  }
  return culled;
}

int VisualOdometry::TriangulateWith(int new_kf, int old_kf) {
  Keyframe& a = map_.keyframes[new_kf];
  Keyframe& b = map_.keyframes[old_kf];
  std::vector<int> qa, tb;
  for (size_t i = 0; i < a.point_of.size(); ++i)
    if (a.point_of[i] < 0) qa.push_back(static_cast<int>(i));
  for (size_t i = 0; i < b.point_of.size(); ++i)
    if (b.point_of[i] < 0) tb.push_back(static_cast<int>(i));
  if (qa.empty() || tb.empty()) return 0;
  cv::Mat query(static_cast<int>(qa.size()), a.features.descriptors.cols, a.features.descriptors.type());
  cv::Mat train(static_cast<int>(tb.size()), b.features.descriptors.cols, b.features.descriptors.type());
  for (size_t i = 0; i < qa.size(); ++i) a.features.descriptors.row(qa[i]).copyTo(query.row(static_cast<int>(i)));
  for (size_t j = 0; j < tb.size(); ++j) b.features.descriptors.row(tb[j]).copyTo(train.row(static_cast<int>(j)));
  const auto knn = Knn(query, train);
  std::vector<cv::DMatch> matches;
  {
    ScopedTimer t(&timer_, Stage::kSelection);
    // x_a^T E x_b = 0 with E from the two poses: only pairs within 2 px of the epipolar line may match.
    const Eigen::Matrix3d E = geometry::EssentialFromPoses(b.pose.Matrix(), a.pose.Matrix());
    std::vector<Eigen::Vector3d> lines(qa.size());
    for (size_t i = 0; i < qa.size(); ++i) {
      const Eigen::Vector3d l = E.transpose() * a.features.normalized[qa[i]].homogeneous();  // line in image b
      lines[i] = l / std::max(1e-12, std::hypot(l.x(), l.y()));
    }
    const double thr = 2.0 / camera_.fx;
    auto gate = [&](int q, int t) { return std::abs(lines[q].dot(b.features.normalized[tb[t]].homogeneous())) < thr; };
    matches = GatedRatioMatch(knn, options_.front_end.knn, train.rows, gate, options_.gated_ratio, options_.front_end.max_hamming,
                              &gate_stats_);
  }

  ScopedTimer t(&timer_, Stage::kTriangulation);
  std::vector<Eigen::Vector2d> xa, xb2;
  for (const cv::DMatch& m : matches) {
    xa.push_back(a.features.normalized[qa[m.queryIdx]]);
    xb2.push_back(b.features.normalized[tb[m.trainIdx]]);
  }
  const std::vector<Eigen::Vector3d> X =
      geometry::Triangulate(a.pose.Matrix(), b.pose.Matrix(), xa, xb2, options_.mapping_triangulation);
  const Eigen::Vector3d ca = a.pose.Center(), cb = b.pose.Center();
  int tracked_now = 0;
  for (int p : a.point_of) tracked_now += p >= 0;
  // A keyframe that tracks few map points (a sharp turn renews the view faster than 1-deg points appear) takes
  // lower-parallax points, as the initial map does, rather than starve until tracking is lost.
  const double min_parallax =
      tracked_now < options_.starving_keyframe_points ? options_.init_min_parallax_deg : options_.min_parallax_deg;
  int created = 0;
  for (size_t k = 0; k < matches.size(); ++k) {
    if (!X[k].allFinite()) continue;
    const int ia = qa[matches[k].queryIdx], ib = tb[matches[k].trainIdx];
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

void VisualOdometry::Finish() {
  for (FrameResult& r : frames_) {
    if (r.status != FrameStatus::kTracked || r.reference_keyframe < 0) continue;
    r.pose = r.keyframe ? map_.keyframes[r.reference_keyframe].pose : r.relative * map_.keyframes[r.reference_keyframe].pose;
  }
}

}  // namespace covis::sfm
