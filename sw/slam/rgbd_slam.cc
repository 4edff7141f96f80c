#include "sw/slam/rgbd_slam.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include "sw/core/cpu_clock.h"
#include "sw/core/error.h"
#include "sw/slam/depth_registration.h"

namespace covis::slam {

void MapOptions::Check() const {
  if (!(voxel > 0)) throw InputError("map: voxel must be positive");
  if (pixel_stride < 1 || pixel_stride > 64) throw InputError("map: pixel_stride must be in 1..64");
  if (!(octomap_resolution > 0)) throw InputError("map: octomap resolution must be positive");
}

void SlamOptions::Check() const {
  camera.Check();
  front_end.Check();
  lifting.Check();
  registration.Check();
  graph.Check();
  loops.Check();
  map.Check();
  if (recent_frames < 1) throw InputError("slam: recent_frames must be >= 1");
  if (keyframe_window < 1) throw InputError("slam: keyframe_window must be >= 1");
  if (!(keyframe_translation > 0) || !(keyframe_rotation_deg > 0)) throw InputError("slam: keyframe thresholds must be positive");
}

const char* FrameStatusName(FrameStatus status) {
  switch (status) {
    case FrameStatus::kTracked: return "tracked";
    case FrameStatus::kLost: return "lost";
    case FrameStatus::kSameDepth: return "same-depth";
    case FrameStatus::kSameColor: return "same-colour";
  }
  return "?";
}

namespace {

bool IsRepeat(FrameStatus s) { return s == FrameStatus::kSameDepth || s == FrameStatus::kSameColor; }

double Since(ProcessCpuClock::time_point t0) { return std::chrono::duration<double>(ProcessCpuClock::now() - t0).count(); }
double WallSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bool SameImage(const cv::Mat& a, const cv::Mat& b) {
  if (a.empty() || b.empty() || a.size() != b.size() || a.type() != b.type()) return false;
  for (int r = 0; r < a.rows; ++r) {
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0) return false;
  }
  return true;
}

double RotationDegrees(const Eigen::Isometry3d& t) { return Eigen::AngleAxisd(t.rotation()).angle() * 180.0 / M_PI; }

// Endres et al.'s treatment of a frame that matched nothing: it stays where its predecessor was, with an
// uncertainty (1 rad, 1 m) that lets any later constraint move it.
Matrix6d WeakPrior() { return Matrix6d::Identity(); }

}  // namespace

RgbdSlam::RgbdSlam(const SlamOptions& options)
    : options_(options), front_end_((options.Check(), CreateFrontEnd(options.front_end))), rng_(options.seed) {}

Registration RgbdSlam::Register(const LiftedFeatures& current, const Stored& reference) {
  Registration r = RegisterFrames(current, reference.features, *front_end_.matcher, front_end_.matcher_run, options_.registration);
  timer_.Add(Stage::kMatching, r.matching_seconds);
  timer_.AddAccel(Stage::kMatching, r.matcher_run, r.matching_seconds);
  timer_.Add(Stage::kMotion, r.motion_seconds);
  return r;
}

void RgbdSlam::AddEdge(int from, int to, EdgeKind kind, const Registration& r) {
  PoseGraphEdge e;
  e.from = from;
  e.to = to;
  e.kind = kind;
  e.measurement = r.motion;
  e.information = r.information;
  e.inliers = r.inliers;
  graph_.edges.push_back(e);
}

bool RgbdSlam::IsResent(const RgbdImages& images, FrameResult* result) {
  const bool same_depth = SameImage(images.raw_depth, last_depth_), same_color = SameImage(images.color, last_color_);
  last_color_ = images.color;
  last_depth_ = images.raw_depth;
  if (!same_depth && !same_color) return false;
  result->status = same_depth ? FrameStatus::kSameDepth : FrameStatus::kSameColor;
  return true;
}

LiftedFeatures RgbdSlam::DetectAndLift(const RgbdImages& images, cv::Mat* depth_metres, cv::Mat* depth_in_color) {
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  const auto t0 = ProcessCpuClock::now();
  front_end_.detector->detectAndCompute(images.gray, cv::noArray(), keypoints, descriptors);
  const double host = Since(t0);
  timer_.Add(Stage::kDetection, host);
  if (front_end_.detector_run) timer_.AddAccel(Stage::kDetection, front_end_.detector_run(), host);
  const auto t1 = ProcessCpuClock::now();
  *depth_metres = DepthToMetres(images.raw_depth, options_.camera);
  *depth_in_color = MapDepthToColor(*depth_metres, options_.camera);
  LiftedFeatures features = LiftFeatures(keypoints, descriptors, *depth_in_color, options_.camera, options_.lifting);
  timer_.Add(Stage::kLifting, Since(t1));
  return features;
}

bool RgbdSlam::RegisterWithLatest(const Stored& current, FrameResult* result) {
  // The recent frames, then the latest keyframes that are not among them.
  std::vector<std::pair<const Stored*, EdgeKind>> references;
  for (auto it = recent_.rbegin(); it != recent_.rend(); ++it) references.emplace_back(&*it, EdgeKind::kRecent);
  const int latest = static_cast<int>(keyframes_.size());
  for (int k = latest - 1; k >= std::max(0, latest - options_.keyframe_window); --k) {
    const Stored& kf = keyframes_[static_cast<size_t>(k)];
    if (!IsRecent(kf.node)) references.emplace_back(&kf, EdgeKind::kKeyframe);
  }
  bool latest_keyframe_registered = false;
  int best_node = -1;
  Eigen::Isometry3d best_motion = Eigen::Isometry3d::Identity();
  for (const auto& [ref, kind] : references) {
    const Registration r = Register(current.features, *ref);
    if (!r.ok) continue;
    AddEdge(ref->node, current.node, kind, r);
    ++result->registrations;
    latest_keyframe_registered = latest_keyframe_registered || (latest > 0 && ref->node == keyframes_.back().node);
    if (r.inliers > result->best_inliers) {
      result->best_inliers = r.inliers;
      best_node = ref->node;
      best_motion = r.motion;
    }
  }
  Eigen::Isometry3d& pose = graph_.poses[static_cast<size_t>(current.node)];
  if (best_node >= 0) {
    pose = graph_.poses[static_cast<size_t>(best_node)] * best_motion;
  } else if (current.node > 0) {
    result->status = FrameStatus::kLost;
    pose = graph_.poses[static_cast<size_t>(current.node - 1)];
    PoseGraphEdge e;
    e.from = current.node - 1;
    e.to = current.node;
    e.kind = EdgeKind::kNoMotion;
    e.information = WeakPrior();
    graph_.edges.push_back(e);
  }
  return latest_keyframe_registered;
}

bool RgbdSlam::WantsKeyframe(const Stored& current, const FrameResult& result, bool latest_keyframe_registered) const {
  if (result.status != FrameStatus::kTracked || current.features.size() == 0) return false;
  if (keyframes_.empty() || !latest_keyframe_registered) return true;
  const Eigen::Isometry3d rel =
      graph_.poses[static_cast<size_t>(keyframes_.back().node)].inverse() * graph_.poses[static_cast<size_t>(current.node)];
  return rel.translation().norm() > options_.keyframe_translation || RotationDegrees(rel) > options_.keyframe_rotation_deg;
}

void RgbdSlam::AddKeyframe(const Stored& current, const RgbdImages& images, const cv::Mat& depth_metres, const cv::Mat& depth_in_color) {
  const auto t0 = ProcessCpuClock::now();
  const RegistrationCheck check = CheckRegistration(depth_metres, images.gray, options_.camera);
  registration_.silhouette_gradient += check.silhouette_gradient * check.silhouette_pixels;
  registration_.silhouette_pixels += check.silhouette_pixels;
  registration_.mean_gradient += check.mean_gradient;
  timer_.Add(Stage::kLifting, Since(t0));
  const auto t1 = ProcessCpuClock::now();
  keyframe_clouds_.push_back(FrameCloud(depth_in_color, images.color, options_.camera, options_.map.pixel_stride, options_.map.voxel));
  timer_.Add(Stage::kMap, Since(t1));
  keyframes_.push_back(current);
}

bool RgbdSlam::IsRecent(int node) const {
  return std::any_of(recent_.begin(), recent_.end(), [node](const Stored& s) { return s.node == node; });
}

void RgbdSlam::Process(const RgbdImages& images, double stamp, const std::string& name) {
  if (finished_) throw InputError("slam: Process() after Finish()");
  const auto cpu0 = ProcessCpuClock::now();
  const auto wall0 = std::chrono::steady_clock::now();
  FrameResult result;
  result.index = static_cast<int>(frames_.size());
  result.stamp = stamp;
  result.name = name;
  if (!IsResent(images, &result)) {
    cv::Mat depth_metres, depth_in_color;
    Stored current;
    current.features = DetectAndLift(images, &depth_metres, &depth_in_color);
    current.frame = result.index;
    current.node = graph_.AddNode(Eigen::Isometry3d::Identity());
    result.detected = current.features.detected;
    result.lifted = static_cast<int>(current.features.size());
    result.node = current.node;
    const bool latest_keyframe_registered = RegisterWithLatest(current, &result);
    result.keyframe = WantsKeyframe(current, result, latest_keyframe_registered);
    if (options_.loop_search == SlamOptions::LoopSearch::kEveryFrame || result.keyframe || result.status == FrameStatus::kLost) {
      TestLoopCandidates(current, &result);
    }
    if (result.keyframe) AddKeyframe(current, images, depth_metres, depth_in_color);
    recent_.push_back(std::move(current));
    while (static_cast<int>(recent_.size()) > options_.recent_frames) recent_.pop_front();
  }
  frames_.push_back(result);
  timer_.AddTotal(Since(cpu0), WallSince(wall0));
  timer_.EndFrame();
}

void RgbdSlam::TestLoopCandidates(const Stored& current, FrameResult* result) {
  std::vector<Eigen::Isometry3d> keyframe_poses;
  for (const Stored& kf : keyframes_) keyframe_poses.push_back(graph_.poses[static_cast<size_t>(kf.node)]);
  const Eigen::Isometry3d pose = graph_.poses[static_cast<size_t>(current.node)];
  for (const int k : SampleLoopCandidates(keyframe_poses, options_.keyframe_window, pose, options_.loops, rng_)) {
    const Stored& kf = keyframes_[static_cast<size_t>(k)];
    if (IsRecent(kf.node)) continue;
    ++loop_tested_;
    const Registration r = Register(current.features, kf);
    if (!r.ok) continue;
    AddEdge(kf.node, current.node, EdgeKind::kLoopClosure, r);
    ++result->registrations;
    if (result->status == FrameStatus::kLost) {  // relocalised against an older keyframe
      result->status = FrameStatus::kTracked;
      graph_.poses[static_cast<size_t>(current.node)] = graph_.poses[static_cast<size_t>(kf.node)] * r.motion;
    }
    result->best_inliers = std::max(result->best_inliers, r.inliers);
  }
}

void RgbdSlam::PoseRepeatedFrames() {
  for (FrameResult& f : frames_) {
    if (!IsRepeat(f.status)) f.pose = graph_.poses[static_cast<size_t>(f.node)];
  }
  for (size_t i = 0; i < frames_.size(); ++i) {
    FrameResult& f = frames_[i];
    if (!IsRepeat(f.status)) continue;
    // The depth camera's pose is that of its capture: a re-sent depth image was taken where its predecessor was.
    if (f.status == FrameStatus::kSameDepth) {
      f.pose = frames_[i - 1].pose;
      continue;
    }
    // A new depth image with a re-sent colour image: the depth capture lies between its neighbours' in time, and
    // the colour shows nothing of it; it gets the pose interpolated at its stamp.
    size_t after = i;
    while (after < frames_.size() && IsRepeat(frames_[after].status)) ++after;
    const FrameResult& a = frames_[i - 1];
    if (after == frames_.size() || !(frames_[after].stamp > a.stamp)) {
      f.pose = a.pose;
      continue;
    }
    const FrameResult& b = frames_[after];
    const double s = std::clamp((f.stamp - a.stamp) / (b.stamp - a.stamp), 0.0, 1.0);
    const Eigen::Quaterniond qa(a.pose.rotation()), qb(b.pose.rotation());
    f.pose = Eigen::Isometry3d::Identity();
    f.pose.linear() = qa.slerp(s, qb).toRotationMatrix();
    f.pose.translation() = (1 - s) * a.pose.translation() + s * b.pose.translation();
  }
}

void RgbdSlam::BuildMaps() {
  VoxelCloud cloud(options_.map.voxel);
  occupancy_ = std::make_unique<OccupancyMap>(options_.map.octomap_resolution);
  for (size_t k = 0; k < keyframes_.size(); ++k) {
    const Eigen::Isometry3d& pose = graph_.poses[static_cast<size_t>(keyframes_[k].node)];
    cloud.Add(keyframe_clouds_[k], pose);
    occupancy_->Insert(keyframe_clouds_[k], pose, options_.camera.max_depth);
  }
  map_points_ = cloud.Points();
}

void RgbdSlam::Finish() {
  if (finished_) return;
  finished_ = true;
  const auto cpu0 = ProcessCpuClock::now();
  const auto wall0 = std::chrono::steady_clock::now();
  {
    const auto t0 = ProcessCpuClock::now();
    graph_report_ = OptimisePoseGraph(&graph_, options_.graph);
    timer_.Add(Stage::kGraph, Since(t0));
  }
  PoseRepeatedFrames();
  {
    const auto t0 = ProcessCpuClock::now();
    BuildMaps();
    timer_.Add(Stage::kMap, Since(t0));
  }
  timer_.AddTotal(Since(cpu0), WallSince(wall0));
}

RegistrationCheck RgbdSlam::registration() const {
  RegistrationCheck r = registration_;
  if (r.silhouette_pixels > 0) r.silhouette_gradient /= r.silhouette_pixels;
  if (!keyframes_.empty()) r.mean_gradient /= static_cast<double>(keyframes_.size());
  return r;
}

LoopStats RgbdSlam::loops() const {
  LoopStats s;
  s.tested = loop_tested_;
  for (const PoseGraphEdge& e : graph_.edges) {
    if (e.kind != EdgeKind::kLoopClosure) continue;
    ++s.registered;
    s.kept += !e.pruned;
  }
  return s;
}

eval::Trajectory RgbdSlam::Trajectory() const {
  eval::Trajectory t;
  for (const FrameResult& f : frames_) {
    if (!t.empty() && !(f.stamp > t.back().stamp)) continue;  // the evaluator needs increasing stamps
    t.push_back({f.stamp, f.pose});
  }
  return t;
}

}  // namespace covis::slam
