#include "sw/sfm/visual_odometry.h"

#include <chrono>

#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis::sfm {
namespace {

using Clock = ProcessCpuClock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
double WallSince(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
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

void VisualOdometry::CheckFrameSize(const Frame& frame) {
  CheckGray8(frame.gray, frame.name.c_str());
  if (camera_.width == 0) {
    camera_.width = frame.gray.cols;
    camera_.height = frame.gray.rows;
  } else if (frame.gray.cols != camera_.width || frame.gray.rows != camera_.height) {
    throw InputError("frame " + frame.name + " is " + std::to_string(frame.gray.cols) + "x" + std::to_string(frame.gray.rows) +
                     " but the sequence/calibration is " + std::to_string(camera_.width) + "x" + std::to_string(camera_.height));
  }
}

FrameStatus VisualOdometry::Process(const Frame& frame) {
  CheckFrameSize(frame);
  const auto start = Clock::now();
  const auto wall_start = std::chrono::steady_clock::now();
  FrameResult result;
  result.index = frame.index;
  result.stamp = frame.stamp;
  result.name = frame.name;
  result.segment = segment_;
  Features features = Detect(frame.gray);
  last_frame_point_of_.assign(features.keypoints.size(), -1);
  FrameStatus status;
  if (failed_) {
    result.status = FrameStatus::kLost;
    frames_.push_back(result);
    status = result.status;
  } else if (!initialised_) {
    status = ProcessWhileInitialising(features, result);
  } else {
    status = ProcessTracking(frame, features, result);
  }
  timer_.EndFrame(Since(start), WallSince(wall_start));
  last_features_ = std::move(features);
  return status;
}

FrameStatus VisualOdometry::ProcessWhileInitialising(const Features& features, const FrameResult& result) {
  frames_.push_back(result);
  if (TryInitialise(features, static_cast<int>(frames_.size()) - 1)) return frames_.back().status;
  int waited = 0;
  for (const FrameResult& f : frames_) waited += f.segment == segment_ && f.status != FrameStatus::kTracked;
  if (waited >= options_.max_init_frames) {
    failed_ = true;
    events_.push_back("initialisation failed: no usable two-view geometry in " + std::to_string(waited) + " frames");
  }
  // A frame waiting for a re-initialisation has no pose: it counts as lost, like the frames before it.
  if (segment_ > 0) frames_.back().status = FrameStatus::kLost;
  return frames_.back().status;
}

FrameStatus VisualOdometry::ProcessTracking(const Frame& frame, const Features& features, FrameResult result) {
  const Tracked tracked = TrackFrame(frame, features);
  result.matches = tracked.matches;
  result.inliers = tracked.inliers;
  if (!tracked.ok) {
    RecordLostFrame(frame, tracked, result);
    return FrameStatus::kLost;
  }
  lost_run_ = 0;
  AdvanceMotionModel(tracked, frame.index);
  result.status = FrameStatus::kTracked;
  result.pose = tracked.pose;
  const bool need_kf = NeedsKeyframe(frame.index, tracked);
  frames_.push_back(result);
  if (need_kf) {
    InsertKeyframe(features, tracked, static_cast<int>(frames_.size()) - 1);
    frames_.back().keyframe = true;
    frames_.back().pose = map_.keyframes.back().pose;
    // The BA moved the newest keyframe; the motion model follows it.
    last_pose_ = map_.keyframes.back().pose;
  }
  SetReference(&frames_.back());
  return FrameStatus::kTracked;
}

void VisualOdometry::RecordLostFrame(const Frame& frame, const Tracked& tracked, FrameResult result) {
  result.status = FrameStatus::kLost;
  ++lost_run_;
  events_.push_back("frame " + std::to_string(frame.index) + " (" + frame.name + "): tracking lost (" +
                    std::to_string(tracked.inliers) + " PnP inliers of " + std::to_string(tracked.matches) + " matches)");
  frames_.push_back(result);
  if (lost_run_ <= options_.max_lost_frames) return;
  if (options_.reinitialise) {
    StartNewSegment(frame.index);
  } else {
    failed_ = true;
    events_.push_back("stopped: lost for more than " + std::to_string(options_.max_lost_frames) + " frames in a row");
  }
}

void VisualOdometry::AdvanceMotionModel(const Tracked& tracked, int frame_index) {
  ScopedTimer t(&timer_, Stage::kEgoMotion);
  velocity_ = tracked.pose * last_pose_.Inverse();
  has_velocity_ = true;
  last_pose_ = tracked.pose;
  last_point_of_ = tracked.point_of;
  last_frame_point_of_ = tracked.point_of;
  anchor_frame_index_ = frame_index;
}

// The newest keyframe becomes the frame's reference; Finish re-anchors the frame's pose to it.
void VisualOdometry::SetReference(FrameResult* result) {
  ScopedTimer t(&timer_, Stage::kEgoMotion);
  result->reference_keyframe = static_cast<int>(map_.keyframes.size()) - 1;
  result->relative = result->pose * map_.keyframes[result->reference_keyframe].pose.Inverse();
}

void VisualOdometry::Finish() {
  for (FrameResult& r : frames_) {
    if (r.status != FrameStatus::kTracked || r.reference_keyframe < 0) continue;
    r.pose = r.keyframe ? map_.keyframes[r.reference_keyframe].pose : r.relative * map_.keyframes[r.reference_keyframe].pose;
  }
}

}  // namespace covis::sfm
