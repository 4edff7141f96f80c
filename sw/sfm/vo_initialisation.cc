// Initialisation of a map segment from two views, and the start of a new segment after a loss.
#include "sw/sfm/visual_odometry.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "sw/sfm/vo_internal.h"

namespace covis::sfm {
namespace {

using vo_detail::ReprojectionPx;

// The fraction `a` of the motion `rel`: rotation slerped from the identity, translation scaled.
Pose PartOf(const Pose& rel, double a) {
  Pose step;
  step.t = a * rel.t;
  step.R = Eigen::Quaterniond::Identity().slerp(a, Eigen::Quaterniond(rel.R)).toRotationMatrix();
  return step;
}

// The per-frame motion that, repeated `steps` times, makes `rel`.
Pose PerFrameMotion(const Pose& rel, double steps) {
  const Eigen::AngleAxisd aa(rel.R);
  Pose velocity;
  velocity.R = Eigen::AngleAxisd(aa.angle() / steps, aa.axis()).toRotationMatrix();
  velocity.t = rel.t / steps;
  return velocity;
}

}  // namespace

bool VisualOdometry::TryInitialise(const Features& features, int frame) {
  pending_.push_back({frame, features});
  if (pending_.size() < 2) return false;
  // Try (reference, current); a degenerate pair steps back to (previous, current), the seed's rule; a too-small
  // baseline just waits for the next frame with the same reference.
  for (int attempt = 0; attempt < 2; ++attempt) {
    const size_t ref_index = attempt == 0 ? 0 : pending_.size() - 2;
    if (attempt == 1 && ref_index == 0) break;
    const InitialPair pair = EstimateInitialPair(ref_index, features, frame);
    if (pair.two_view.status == geometry::TwoViewStatus::kSmallBaseline) return false;
    if (pair.two_view.status != geometry::TwoViewStatus::kOk) {
      if (attempt == 1 || pending_.size() == 2) {
        RestartInitialisationFromLastFrame();
        return false;
      }
      continue;
    }
    return InitialiseFrom(pair, features);
  }
  return false;
}

VisualOdometry::InitialPair VisualOdometry::EstimateInitialPair(size_t ref_index, const Features& features, int frame) {
  const Pending& ref = pending_[ref_index];
  InitialPair pair;
  pair.ref_index = ref_index;
  pair.ref_frame = ref.frame;
  pair.frame = frame;
  pair.matches = MatchUngated(ref.features, features);
  pair.two_view = EstimateRelativePose(ref.features, features, pair.matches);
  events_.push_back(DescribeInitialPair(pair));
  return pair;
}

std::vector<cv::DMatch> VisualOdometry::MatchUngated(const Features& query, const Features& train) {
  const auto knn = Knn(query.descriptors, train.descriptors);
  ScopedTimer t(&timer_, Stage::kSelection);
  return GatedRatioMatch(knn, options_.front_end.knn, train.descriptors.rows, nullptr, options_.front_end.ratio,
                         options_.front_end.max_hamming, &gate_stats_);
}

geometry::TwoViewResult VisualOdometry::EstimateRelativePose(const Features& ref, const Features& current,
                                                             const std::vector<cv::DMatch>& matches) {
  std::vector<Eigen::Vector2d> x0, x1;
  for (const cv::DMatch& m : matches) {
    x0.push_back(ref.normalized[m.queryIdx]);
    x1.push_back(current.normalized[m.trainIdx]);
  }
  geometry::TwoViewResult tv = geometry::EstimateTwoView(x0, x1, camera_.fx, options_.two_view);
  timer_.Add(Stage::kEssential, tv.essential_seconds);
  timer_.Add(Stage::kTriangulation, tv.triangulation_seconds);
  return tv;
}

std::string VisualOdometry::DescribeInitialPair(const InitialPair& pair) const {
  const geometry::TwoViewResult& tv = pair.two_view;
  std::ostringstream msg;
  msg << "init frames " << frames_[pair.ref_frame].index << "-" << frames_[pair.frame].index << ": " << pair.matches.size()
      << " matches, " << tv.essential_inliers << " epipolar inliers, " << tv.inliers << " triangulated, parallax median "
      << tv.median_parallax_deg << " / rank-" << options_.two_view.parallax_rank << " " << tv.ranked_parallax_deg
      << " deg, rotation-free flow " << tv.rotation_free_flow_px << " px (" << tv.flow_to_parallax
      << " of the parallax): " << geometry::ToString(tv.status);
  return msg.str();
}

// Nothing older to fall back on: the current frame becomes the reference, the frames before it wait in skipped_.
void VisualOdometry::RestartInitialisationFromLastFrame() {
  Pending last = pending_.back();
  pending_.pop_back();
  for (Pending& p : pending_) skipped_.push_back(std::move(p));
  if (static_cast<int>(skipped_.size()) > options_.max_init_frames) skipped_.erase(skipped_.begin());
  pending_.clear();
  pending_.push_back(std::move(last));
}

bool VisualOdometry::InitialiseFrom(const InitialPair& pair, const Features& features) {
  const int b = static_cast<int>(map_.keyframes.size());  // first keyframe of the new segment
  const size_t points_before = map_.points.size();
  AddInitialKeyframes(pair, features);
  const int created = AddInitialPoints(pair, b);
  if (created < options_.two_view.min_inliers) {
    events_.push_back("init rejected: only " + std::to_string(created) + " well-conditioned points");
    map_.keyframes.resize(b);
    map_.points.resize(points_before);
    return false;
  }
  segment_first_keyframe_ = b;
  RunLocalBundleAdjustment();
  initialised_ = true;
  MarkInitialReference(pair, b);
  PoseFramesBetweenInitialPair(pair.ref_index, b);
  PoseSkippedFrames(b);
  StartTrackingAfterInitialisation(pair, b, created);
  pending_.clear();
  return true;
}

// Two keyframes: the reference at the origin, the current one at unit baseline; a re-initialisation then maps
// this frame onto the anchor (see StartNewSegment).
void VisualOdometry::AddInitialKeyframes(const InitialPair& pair, const Features& features) {
  const geometry::TwoViewResult& tv = pair.two_view;
  const Pending& ref = pending_[pair.ref_index];
  Pose p0, p1{tv.R, tv.t};
  if (has_anchor_) {
    const int gap0 = frames_[ref.frame].index - anchor_frame_index_;
    const int gap1 = frames_[pair.frame].index - frames_[ref.frame].index;
    Pose a = anchor_pose_;
    for (int i = 0; i < gap0; ++i) a = anchor_velocity_ * a;
    const double s = std::max(1e-6, anchor_velocity_.t.norm() * gap1);
    const Eigen::Vector3d ca = a.Center();
    p0 = a;
    p1 = Pose{tv.R * a.R, -tv.R * a.R * ca + s * tv.t};
  }
  Keyframe k0{frames_[ref.frame].index, p0, ref.features, std::vector<int>(ref.features.keypoints.size(), -1)};
  Keyframe k1{frames_[pair.frame].index, p1, features, std::vector<int>(features.keypoints.size(), -1)};
  map_.keyframes.push_back(std::move(k0));
  map_.keyframes.push_back(std::move(k1));
}

// The pair's triangulated inliers that are well conditioned (parallax, reprojection in both keyframes); returns
// how many became map points.
int VisualOdometry::AddInitialPoints(const InitialPair& pair, int first_keyframe) {
  const int b = first_keyframe;
  const geometry::TwoViewResult& tv = pair.two_view;
  const Keyframe& k0 = map_.keyframes[b];
  const Keyframe& k1 = map_.keyframes[b + 1];
  const Eigen::Vector3d c0 = k0.pose.Center(), c1 = k1.pose.Center();
  const double scale = (c1 - c0).norm();
  int created = 0;
  for (size_t i = 0; i < pair.matches.size(); ++i) {
    if (!tv.inlier[i]) continue;
    // tv.points are in the reference camera's frame at unit baseline.
    const Eigen::Vector3d X = k0.pose.R.transpose() * (scale * tv.points[i]) + c0;
    if (geometry::ParallaxAngle(X, c0, c1) * 180.0 / M_PI < options_.init_min_parallax_deg) continue;
    const cv::DMatch& m = pair.matches[i];
    if (ReprojectionPx(camera_, k0.pose, X, k0.features.pixels[m.queryIdx]) > 2 * options_.pnp_reprojection_px ||
        ReprojectionPx(camera_, k1.pose, X, k1.features.pixels[m.trainIdx]) > 2 * options_.pnp_reprojection_px) {
      continue;
    }
    const int p = map_.AddPoint(X);
    map_.Observe(p, b, m.queryIdx);
    map_.Observe(p, b + 1, m.trainIdx);
    ++created;
  }
  return created;
}

void VisualOdometry::MarkInitialReference(const InitialPair& pair, int first_keyframe) {
  FrameResult& r0 = frames_[pair.ref_frame];
  r0.status = FrameStatus::kTracked;
  r0.keyframe = true;
  r0.pose = map_.keyframes[first_keyframe].pose;
  r0.reference_keyframe = first_keyframe;
  r0.segment = segment_;
}

// Frames between reference and current were never posed: they are tracked against the new map, each from the
// pose interpolated between the two keyframes.
void VisualOdometry::PoseFramesBetweenInitialPair(size_t ref_index, int first_keyframe) {
  const int b = first_keyframe;
  const Pose rel1 = map_.keyframes[b + 1].pose * map_.keyframes[b].pose.Inverse();
  for (size_t k = ref_index + 1; k + 1 < pending_.size(); ++k) {
    const double a = static_cast<double>(k - ref_index) / static_cast<double>(pending_.size() - 1 - ref_index);
    const Pose guess = PartOf(rel1, a) * map_.keyframes[b].pose;
    Tracked t = TrackWith(pending_[k].features,
                          SearchMap(pending_[k].features, LocalPoints(), &guess, options_.wide_search_radius_px), guess,
                          options_.wide_search_radius_px);
    if (t.ok) RecordLateTrackedFrame(&frames_[pending_[k].frame], t, b + 1);
  }
}

// Frames before the reference (dropped as degenerate pairs) are posed against the map, nearest first.
void VisualOdometry::PoseSkippedFrames(int first_keyframe) {
  const int b = first_keyframe;
  for (auto it = skipped_.rbegin(); it != skipped_.rend(); ++it) {
    const Pose guess = map_.keyframes[b].pose;
    Tracked t = TrackWith(it->features, SearchMap(it->features, LocalPoints(), &guess, options_.wide_search_radius_px), guess,
                          options_.wide_search_radius_px);
    if (!t.ok) t = TrackWith(it->features, SearchMap(it->features, LocalPoints(), nullptr, 0), guess, 0);
    if (!t.ok) break;  // older ones overlap the map even less
    RecordLateTrackedFrame(&frames_[it->frame], t, b);
  }
  skipped_.clear();
}

void VisualOdometry::RecordLateTrackedFrame(FrameResult* result, const Tracked& tracked, int reference_keyframe) const {
  result->status = FrameStatus::kTracked;
  result->pose = tracked.pose;
  result->reference_keyframe = reference_keyframe;
  result->relative = tracked.pose * map_.keyframes[reference_keyframe].pose.Inverse();
  result->inliers = tracked.inliers;
  result->matches = tracked.matches;
  result->segment = segment_;
}

// The current frame of the pair is the second keyframe; tracking starts from it with the pair's motion spread
// evenly over the frames between them as the constant velocity.
void VisualOdometry::StartTrackingAfterInitialisation(const InitialPair& pair, int first_keyframe, int created) {
  const int b = first_keyframe;
  FrameResult& cur = frames_[pair.frame];
  cur.status = FrameStatus::kTracked;
  cur.keyframe = true;
  cur.pose = map_.keyframes[b + 1].pose;
  cur.reference_keyframe = b + 1;
  cur.inliers = created;
  cur.segment = segment_;
  last_pose_ = cur.pose;
  const double steps = static_cast<double>(pending_.size() - 1 - pair.ref_index);
  velocity_ = PerFrameMotion(map_.keyframes[b + 1].pose * map_.keyframes[b].pose.Inverse(), steps);
  has_velocity_ = true;
  last_point_of_ = map_.keyframes[b + 1].point_of;
  last_frame_point_of_ = last_point_of_;
  last_keyframe_tracked_ = created;
  anchor_frame_index_ = frames_[pair.frame].index;
  events_.push_back((segment_ > 0 ? "re-initialised on frames " : "initialised on frames ") +
                    std::to_string(frames_[pair.ref_frame].index) + "-" + std::to_string(frames_[pair.frame].index) +
                    " with " + std::to_string(created) + " points" +
                    (segment_ > 0 ? " (pose and scale carried over from the last tracked frame by constant motion: approximate)" : ""));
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

}  // namespace covis::sfm
