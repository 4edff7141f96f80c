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


// Uniform grid over the image for radius searches around predicted projections.
class KeypointGrid {
 public:
  KeypointGrid(const std::vector<cv::Point2f>& pixels, int width, int height, int cell)
      : cell_(cell), cols_(width / cell + 1), rows_(height / cell + 1), cells_(cols_ * rows_) {
    for (size_t i = 0; i < pixels.size(); ++i) {
      const int cx = std::clamp(static_cast<int>(pixels[i].x) / cell_, 0, cols_ - 1);
      const int cy = std::clamp(static_cast<int>(pixels[i].y) / cell_, 0, rows_ - 1);
      cells_[cy * cols_ + cx].push_back(static_cast<int>(i));
    }
  }
  template <typename Fn>
  void ForEachNear(double x, double y, double r, Fn fn) const {
    const int x0 = std::max(0, static_cast<int>((x - r) / cell_)), x1 = std::min(cols_ - 1, static_cast<int>((x + r) / cell_));
    const int y0 = std::max(0, static_cast<int>((y - r) / cell_)), y1 = std::min(rows_ - 1, static_cast<int>((y + r) / cell_));
    for (int cy = y0; cy <= y1; ++cy)
      for (int cx = x0; cx <= x1; ++cx)
        for (int i : cells_[cy * cols_ + cx]) fn(i);
  }

 private:
  int cell_, cols_, rows_;
  std::vector<std::vector<int>> cells_;
};

double ReprojectionPx(const Camera& cam, const Pose& pose, const Eigen::Vector3d& X, const cv::Point2f& px) {
  const Eigen::Vector3d p = pose.Apply(X);
  if (p.z() <= 0) return std::numeric_limits<double>::infinity();
  return std::hypot(cam.fx * p.x() / p.z() + cam.cx - px.x, cam.fy * p.y() / p.z() + cam.cy - px.y);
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
  if (max_keyframe_gap < 1) throw InputError("sfm: max_keyframe_gap must be >= 1");
  if (!(keyframe_tracked_ratio > 0 && keyframe_tracked_ratio < 1)) throw InputError("sfm: keyframe_tracked_ratio must be in (0,1)");
  if (!(min_parallax_deg >= 0)) throw InputError("sfm: min_parallax_deg must be >= 0");
  if (max_init_frames < 2 || max_lost_frames < 0) throw InputError("sfm: bad max_init_frames / max_lost_frames");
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
  front_end_ = CreateFrontEnd(options_.front_end);
}

Features VisualOdometry::Detect(const cv::Mat& gray) {
  ScopedTimer t(&timer_, Stage::kDetection);
  Features f;
  front_end_.detector->detectAndCompute(gray, cv::noArray(), f.keypoints, f.descriptors);
  std::vector<cv::Point2f> raw(f.keypoints.size());
  for (size_t i = 0; i < raw.size(); ++i) raw[i] = f.keypoints[i].pt;
  f.pixels = camera_.Undistort(raw);
  f.normalized.resize(f.pixels.size());
  for (size_t i = 0; i < f.pixels.size(); ++i) f.normalized[i] = camera_.Normalize(f.pixels[i]);
  return f;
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
  Features features = Detect(frame.gray);

  if (failed_) {
    result.status = FrameStatus::kLost;
  } else if (!initialised_) {
    frames_.push_back(result);
    if (TryInitialise(features, static_cast<int>(frames_.size()) - 1)) {
      timer_.EndFrame(Since(start), WallSince(wall_start));
      last_features_ = std::move(features);
      return frames_.back().status;
    }
    if (static_cast<int>(frames_.size()) >= options_.max_init_frames) {
      failed_ = true;
      events_.push_back("initialisation failed: no usable two-view geometry in the first " + std::to_string(frames_.size()) + " frames");
    }
    timer_.EndFrame(Since(start), WallSince(wall_start));
    last_features_ = std::move(features);
    return frames_.back().status;
  } else {
    Pose predicted = last_pose_;
    if (has_velocity_) predicted = velocity_ * last_pose_;
    Tracked tracked = TrackLocalMap(features, predicted, options_.search_radius_px, true);
    if (!tracked.ok) tracked = TrackLocalMap(features, predicted, options_.wide_search_radius_px, true);
    if (!tracked.ok) tracked = TrackLocalMap(features, last_pose_, 0, false);  // no motion prior at all
    result.matches = tracked.matches;
    result.inliers = tracked.inliers;
    if (!tracked.ok) {
      result.status = FrameStatus::kLost;
      ++lost_run_;
      events_.push_back("frame " + std::to_string(frame.index) + " (" + frame.name + "): tracking lost (" +
                        std::to_string(tracked.inliers) + " PnP inliers of " + std::to_string(tracked.matches) + " matches)");
      has_velocity_ = false;
      if (lost_run_ > options_.max_lost_frames) {
        failed_ = true;
        events_.push_back("stopped: lost for more than " + std::to_string(options_.max_lost_frames) + " frames in a row");
      }
    } else {
      lost_run_ = 0;
      {
        ScopedTimer t(&timer_, Stage::kEgoMotion);
        velocity_ = tracked.pose * last_pose_.Inverse();
        has_velocity_ = true;
        last_pose_ = tracked.pose;
        last_point_of_ = tracked.point_of;
      }
      result.status = FrameStatus::kTracked;
      result.pose = tracked.pose;
      const int last_kf = static_cast<int>(map_.keyframes.size()) - 1;
      const bool need_kf = frame.index - map_.keyframes[last_kf].frame >= options_.max_keyframe_gap ||
                           tracked.inliers < options_.keyframe_tracked_ratio * last_keyframe_tracked_;
      frames_.push_back(result);
      if (need_kf) {
        frames_.back().matches = tracked.matches;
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
      timer_.EndFrame(Since(start), WallSince(wall_start));
      last_features_ = std::move(features);
      return FrameStatus::kTracked;
    }
  }
  frames_.push_back(result);
  timer_.EndFrame(Since(start), WallSince(wall_start));
  last_features_ = std::move(features);
  return result.status;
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
    double knn = 0, sel = 0;
    const std::vector<cv::DMatch> matches =
        RatioMatch(*front_end_.matcher, ref.features.descriptors, features.descriptors, cv::Mat(), options_.front_end.ratio,
                   options_.front_end.max_hamming, &knn, &sel);
    timer_.Add(Stage::kMatching, knn);
    timer_.Add(Stage::kSelection, sel);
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
        << tv.inliers << " inliers, median parallax " << tv.median_parallax_deg << " deg: " << geometry::ToString(tv.status);
    events_.push_back(msg.str());
    if (tv.status == geometry::TwoViewStatus::kSmallBaseline) return false;
    if (tv.status != geometry::TwoViewStatus::kOk) {
      if (attempt == 1 || pending_.size() == 2) {
        // Nothing older to fall back on: restart from the current frame.
        Pending last = pending_.back();
        pending_.clear();
        pending_.push_back(std::move(last));
        return false;
      }
      continue;
    }
    // Two keyframes: the reference at the origin, the current one at unit baseline.
    Keyframe k0{frames_[ref.frame].index, Pose{}, ref.features, std::vector<int>(ref.features.keypoints.size(), -1)};
    Keyframe k1{frames_[frame].index, Pose{tv.R, tv.t}, features, std::vector<int>(features.keypoints.size(), -1)};
    map_.keyframes.push_back(std::move(k0));
    map_.keyframes.push_back(std::move(k1));
    const Eigen::Vector3d c1 = map_.keyframes[1].pose.Center();
    int created = 0;
    for (size_t i = 0; i < matches.size(); ++i) {
      if (!tv.inlier[i]) continue;
      const Eigen::Vector3d& X = tv.points[i];
      if (geometry::ParallaxAngle(X, Eigen::Vector3d::Zero(), c1) * 180.0 / M_PI < options_.min_parallax_deg) continue;
      if (ReprojectionPx(camera_, map_.keyframes[0].pose, X, ref.features.pixels[matches[i].queryIdx]) > 2 * options_.pnp_reprojection_px ||
          ReprojectionPx(camera_, map_.keyframes[1].pose, X, features.pixels[matches[i].trainIdx]) > 2 * options_.pnp_reprojection_px) {
        continue;
      }
      const int p = map_.AddPoint(X);
      map_.Observe(p, 0, matches[i].queryIdx);
      map_.Observe(p, 1, matches[i].trainIdx);
      ++created;
    }
    if (created < options_.two_view.min_inliers) {
      events_.push_back("init rejected: only " + std::to_string(created) + " well-conditioned points");
      map_ = Map();
      return false;
    }
    RunLocalBundleAdjustment();
    initialised_ = true;
    // Frames between reference and current were never posed: track them against the new map now.
    frames_[ref.frame].status = FrameStatus::kTracked;
    frames_[ref.frame].keyframe = true;
    frames_[ref.frame].pose = map_.keyframes[0].pose;
    frames_[ref.frame].reference_keyframe = 0;
    for (size_t k = ref_index + 1; k + 1 < pending_.size(); ++k) {
      const double a = static_cast<double>(k - ref_index) / static_cast<double>(pending_.size() - 1 - ref_index);
      Pose guess;
      guess.t = a * map_.keyframes[1].pose.t;
      guess.R = Eigen::Quaterniond::Identity().slerp(a, Eigen::Quaterniond(map_.keyframes[1].pose.R)).toRotationMatrix();
      Tracked t = TrackLocalMap(pending_[k].features, guess, options_.wide_search_radius_px, true);
      FrameResult& r = frames_[pending_[k].frame];
      if (t.ok) {
        r.status = FrameStatus::kTracked;
        r.pose = t.pose;
        r.reference_keyframe = 1;
        r.relative = t.pose * map_.keyframes[1].pose.Inverse();
        r.inliers = t.inliers;
        r.matches = t.matches;
      }
    }
    FrameResult& cur = frames_[frame];
    cur.status = FrameStatus::kTracked;
    cur.keyframe = true;
    cur.pose = map_.keyframes[1].pose;
    cur.reference_keyframe = 1;
    cur.inliers = created;
    last_pose_ = cur.pose;
    // Constant velocity per frame from the initial pair.
    const double steps = static_cast<double>(pending_.size() - 1 - ref_index);
    const Eigen::AngleAxisd aa(map_.keyframes[1].pose.R);
    velocity_.R = Eigen::AngleAxisd(aa.angle() / steps, aa.axis()).toRotationMatrix();
    velocity_.t = map_.keyframes[1].pose.t / steps;
    has_velocity_ = true;
    last_point_of_ = map_.keyframes[1].point_of;
    last_keyframe_tracked_ = created;
    events_.push_back("initialised on frames " + std::to_string(frames_[ref.frame].index) + "-" + std::to_string(frames_[frame].index) +
                      " with " + std::to_string(created) + " points");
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
  for (int k = std::max(0, n - options_.local_map_keyframes); k < n; ++k) {
    for (int p : map_.keyframes[k].point_of) add(p);
  }
  return ids;
}

VisualOdometry::Tracked VisualOdometry::TrackLocalMap(const Features& features, const Pose& predicted, double radius,
                                                      bool use_mask) {
  const std::vector<int> local = LocalPoints();
  std::vector<int> candidates;
  cv::Mat mask;
  std::vector<cv::DMatch> matches;
  double knn = 0, sel = 0;
  {
    const auto t0 = Clock::now();
    if (use_mask) {
      const KeypointGrid grid(features.pixels, camera_.width, camera_.height, 32);
      std::vector<std::pair<int, cv::Point2f>> projected;
      for (int p : local) {
        const Eigen::Vector3d x = predicted.Apply(map_.points[p].X);
        if (x.z() <= 0) continue;
        const double u = camera_.fx * x.x() / x.z() + camera_.cx, v = camera_.fy * x.y() / x.z() + camera_.cy;
        if (u < -radius || v < -radius || u > camera_.width + radius || v > camera_.height + radius) continue;
        projected.push_back({p, cv::Point2f(static_cast<float>(u), static_cast<float>(v))});
      }
      mask = cv::Mat::zeros(static_cast<int>(projected.size()), static_cast<int>(features.keypoints.size()), CV_8U);
      const double r2 = radius * radius;
      for (size_t k = 0; k < projected.size(); ++k) {
        candidates.push_back(projected[k].first);
        uchar* row = mask.ptr<uchar>(static_cast<int>(k));
        const cv::Point2f c = projected[k].second;
        grid.ForEachNear(c.x, c.y, radius, [&](int i) {
          const float dx = features.pixels[i].x - c.x, dy = features.pixels[i].y - c.y;
          if (dx * dx + dy * dy <= r2) row[i] = 1;
        });
      }
    } else {
      candidates = local;
    }
    sel += Since(t0);
  }
  cv::Mat query(static_cast<int>(candidates.size()), features.descriptors.cols, features.descriptors.type());
  for (size_t k = 0; k < candidates.size(); ++k) map_.points[candidates[k]].descriptor.copyTo(query.row(static_cast<int>(k)));
  matches = RatioMatch(*front_end_.matcher, query, features.descriptors, mask, options_.front_end.ratio,
                       options_.front_end.max_hamming, &knn, &sel);
  timer_.Add(Stage::kMatching, knn);
  timer_.Add(Stage::kSelection, sel);
  return SolvePose(features, matches, candidates);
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
  for (int back = 1; back <= 2 && id - back >= 0; ++back) TriangulateWith(id, id - back);
  RunLocalBundleAdjustment();
  // Later frames are compared with everything this keyframe holds, new points included (ORB-SLAM's rule).
  int tracked_now = 0;
  for (int p : map_.keyframes[id].point_of) tracked_now += p >= 0;
  last_keyframe_tracked_ = tracked_now;
  last_point_of_ = map_.keyframes[id].point_of;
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
  cv::Mat mask;
  {
    ScopedTimer t(&timer_, Stage::kEssential);
    // x_a^T E x_b = 0 with E from the two poses: only pairs within 2 px of the epipolar line may match.
    const Eigen::Matrix3d E = geometry::EssentialFromPoses(b.pose.Matrix(), a.pose.Matrix());
    mask = cv::Mat::zeros(static_cast<int>(qa.size()), static_cast<int>(tb.size()), CV_8U);
    const double thr = 2.0 / camera_.fx;
    std::vector<Eigen::Vector3d> xb(tb.size());
    for (size_t j = 0; j < tb.size(); ++j) xb[j] = b.features.normalized[tb[j]].homogeneous();
    for (size_t i = 0; i < qa.size(); ++i) {
      const Eigen::Vector3d l = E.transpose() * a.features.normalized[qa[i]].homogeneous();  // line in image b
      const double inv = 1.0 / std::max(1e-12, std::hypot(l.x(), l.y()));
      uchar* row = mask.ptr<uchar>(static_cast<int>(i));
      for (size_t j = 0; j < tb.size(); ++j) row[j] = std::abs(l.dot(xb[j])) * inv < thr;
    }
  }
  cv::Mat query(static_cast<int>(qa.size()), a.features.descriptors.cols, a.features.descriptors.type());
  cv::Mat train(static_cast<int>(tb.size()), b.features.descriptors.cols, b.features.descriptors.type());
  for (size_t i = 0; i < qa.size(); ++i) a.features.descriptors.row(qa[i]).copyTo(query.row(static_cast<int>(i)));
  for (size_t j = 0; j < tb.size(); ++j) b.features.descriptors.row(tb[j]).copyTo(train.row(static_cast<int>(j)));
  double knn = 0, sel = 0;
  const std::vector<cv::DMatch> matches = RatioMatch(*front_end_.matcher, query, train, mask, options_.front_end.ratio,
                                                     options_.front_end.max_hamming, &knn, &sel);
  timer_.Add(Stage::kMatching, knn);
  timer_.Add(Stage::kSelection, sel);

  ScopedTimer t(&timer_, Stage::kTriangulation);
  std::vector<Eigen::Vector2d> xa, xb2;
  for (const cv::DMatch& m : matches) {
    xa.push_back(a.features.normalized[qa[m.queryIdx]]);
    xb2.push_back(b.features.normalized[tb[m.trainIdx]]);
  }
  const std::vector<Eigen::Vector3d> X =
      geometry::Triangulate(a.pose.Matrix(), b.pose.Matrix(), xa, xb2, options_.mapping_triangulation);
  const Eigen::Vector3d ca = a.pose.Center(), cb = b.pose.Center();
  int created = 0;
  for (size_t k = 0; k < matches.size(); ++k) {
    if (!X[k].allFinite()) continue;
    const int ia = qa[matches[k].queryIdx], ib = tb[matches[k].trainIdx];
    if (geometry::ParallaxAngle(X[k], ca, cb) * 180.0 / M_PI < options_.min_parallax_deg) continue;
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
  for (int k = std::max(0, n - options_.window_keyframes); k < n; ++k) window.push_back(k);
  LocalBundleAdjust(&map_, window, camera_, options_.bundle_adjustment, options_.front_end.scale_factor);
}

void VisualOdometry::Finish() {
  for (FrameResult& r : frames_) {
    if (r.status != FrameStatus::kTracked || r.reference_keyframe < 0) continue;
    r.pose = r.keyframe ? map_.keyframes[r.reference_keyframe].pose : r.relative * map_.keyframes[r.reference_keyframe].pose;
  }
}

}  // namespace covis::sfm
