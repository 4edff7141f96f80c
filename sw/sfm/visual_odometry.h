#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "sw/geometry/two_view.h"
#include "sw/sfm/bundle_adjustment.h"
#include "sw/sfm/camera.h"
#include "sw/sfm/front_end.h"
#include "sw/sfm/map.h"
#include "sw/sfm/sequence.h"
#include "sw/sfm/stage_timing.h"

namespace covis::sfm {

struct VisualOdometryOptions {
  FrontEndOptions front_end;
  // Builds the front end from `front_end`; empty = CreateFrontEnd. The demo injects checking wrappers here.
  std::function<FrontEnd(const FrontEndOptions&)> front_end_factory;
  geometry::TwoViewOptions two_view;
  BundleAdjustmentOptions bundle_adjustment;
  double search_radius_px = 15;        // guided matching window around a map point's predicted projection
  double wide_search_radius_px = 80;   // second try when the motion model was wrong
  int min_tracked = 30;                // fewer PnP inliers than this = tracking lost
  double pnp_reprojection_px = 3.0;
  int pnp_iterations = 200;
  int local_map_keyframes = 5;         // map points of the last N keyframes are searched in every frame
  int window_keyframes = 6;            // sliding window of the local bundle adjustment
  // Keyframe rule: a frame tracking < keyframe_tracked_ratio of the last keyframe's points, or, once
  // max_keyframe_gap frames have passed, one whose baseline to the last keyframe reaches keyframe_baseline_ratio
  // of the median depth of its tracked points (the parallax new points will have: slow motion waits for it), or any
  // frame keyframe_hard_gap frames after the last keyframe.
  int max_keyframe_gap = 3;
  double keyframe_baseline_ratio = 0.0;
  int keyframe_hard_gap = 10;
  // New map points between keyframes: linear DLT by default, because the bundle adjustment that follows
  // minimises the same reprojection error the optimal correction would (and costs less than cv::correctMatches).
  geometry::TriangulationMethod mapping_triangulation = geometry::TriangulationMethod::kLinear;
  // New keyframe when a frame tracks fewer than this fraction of the last keyframe's map points: half of the view
  // renewed means the newest structure must be triangulated before tracking starves.
  double keyframe_tracked_ratio = 0.5;
  int triangulation_keyframes = 2;     // a new keyframe is matched against this many previous ones for new points
  // New points between keyframes need this much angle between their two rays. The depth of a point seen at a small
  // angle is biased far (depth ~ 1 / parallax and the noise is symmetric in the angle, not the depth); such points,
  // tracked by the next frames, inflate their translation, and the map's scale grows keyframe after keyframe (KITTI
  // 07's slow left turn: +28 % in 30 frames at 0.5 deg).
  double min_parallax_deg = 1.0;
  // The same for the points of the initial two-view map: lower, because a slow start offers little parallax for
  // many frames and the first map must hold enough points to track with; the bundle adjustment of the first
  // keyframes (with their scale fixed, see BundleAdjustmentOptions::min_fixed_poses) refines them.
  double init_min_parallax_deg = 0.5;
  // A keyframe tracking fewer map points than this uses init_min_parallax_deg for its new points (0 = never).
  // 5 x min_tracked: KITTI 07 with 1900 features lost 6 frames in its sharpest turn (inliers 208 -> 44 in 6 frames)
  // without it.
  int starving_keyframe_points = 150;
  int max_init_frames = 40;            // give up initialising after this many frames
  // Consecutive lost frames (each one tried against the local map, then against the points of the last
  // relocalisation_keyframes keyframes without a motion prior) before the map is given up: then a new map segment
  // is initialised from two views (reinitialise) or the run stops.
  int max_lost_frames = 5;
  bool reinitialise = true;
  int relocalisation_keyframes = 20;
  int search_cell_px = 128;            // cell size of the tiled map-point search
  // Lowe's ratio for searches with a geometric gate (tracking with a motion prior, new points along epipolar
  // lines); ungated searches (initialisation, tracking without a prior) keep front_end.ratio. Inside a 15 px window
  // the second-best candidate is mostly the same corner detected at the next pyramid level, so 0.8 dropped true
  // matches: only 48 % of the points a keyframe created were found again in the next frame (KITTI 07).
  double gated_ratio = 0.9;
  // Before triangulating, a new keyframe adopts the map points of the last local_map_keyframes keyframes that
  // project within fuse_radius_px x (pyramid scale of the keypoint's level) of one of its unassigned keypoints at a
  // descriptor distance <= fuse_max_hamming (the nearest such keypoint). A point that tracking missed in this frame
  // keeps its track instead of ending with two observations while its keypoint becomes a duplicate; longer tracks
  // tie the scale of consecutive keyframes together (64 % of KITTI 07's points had two observations). 0 = off.
  double fuse_radius_px = 3.0;
  int fuse_max_hamming = 50;
  // A point triangulated at keyframe K from two views that keyframe K + N has not observed as well (tracked or
  // fused) is dropped (0 = never): two views agree with a wrong match along the epipolar line, a third rarely does.
  int cull_unconfirmed_after = 1;
  void Check() const;
};

enum class FrameStatus { kInitialising, kTracked, kLost };
const char* ToString(FrameStatus status);

struct FrameResult {
  int index = 0;
  double stamp = 0;
  std::string name;
  FrameStatus status = FrameStatus::kInitialising;
  bool keyframe = false;
  Pose pose;              // world-to-camera; final value after the run (re-anchored to its reference keyframe)
  int reference_keyframe = -1;
  Pose relative;          // pose relative to the reference keyframe at tracking time
  int matches = 0, inliers = 0;
  int segment = 0;        // map segment: 0, then +1 per re-initialisation after a loss
};

class VisualOdometry {
 public:
  VisualOdometry(const Camera& camera, const VisualOdometryOptions& options);
  // Processes one frame; returns its status (kLost = this frame has no pose). Throws InputError for a frame whose
  // size differs from the calibration.
  FrameStatus Process(const Frame& frame);
  // Re-anchors every frame pose to the final (bundle-adjusted) pose of its reference keyframe.
  void Finish();

  // Lost for more than max_lost_frames in a row and re-initialisation disabled or impossible: the run stopped.
  bool failed() const { return failed_; }
  int segments() const { return segment_ + 1; }
  // How the gated selections over unrestricted k-NN went (undecidable = dropped because k was too small to decide).
  const GateStats& gate_stats() const { return gate_stats_; }
  const Map& map() const { return map_; }
  const std::vector<FrameResult>& frames() const { return frames_; }
  const StageTimer& timer() const { return timer_; }
  const std::vector<std::string>& events() const { return events_; }
  const FrontEnd& front_end() const { return front_end_; }
  // Features of the last processed frame, for visualisation.
  const Features& last_features() const { return last_features_; }
  // Per keypoint of the last processed frame: the map point it was matched to (PnP inlier), or -1.
  const std::vector<int>& last_point_of() const { return last_frame_point_of_; }

 private:
  struct Tracked {
    bool ok = false;
    Pose pose;
    std::vector<int> point_of;  // per keypoint of the frame
    int matches = 0, inliers = 0;
  };
  // k-NN of map points against a frame's keypoints. With a predicted pose the image is cut into cells and each
  // cell's projected points are searched only against the keypoints within `radius` of the cell (one matcher call
  // per cell, results in frame indices), so the radius gate afterwards is decided from the k neighbours almost
  // always; without one, a single unrestricted search.
  struct MapSearch {
    std::vector<int> candidates;  // map point per query row
    std::vector<std::vector<cv::DMatch>> knn;
  };
  // Initialisation candidates: the reference frame and the frames after it.
  struct Pending {
    int frame;
    Features features;
  };
  // A pair of pending frames and their two-view geometry.
  struct InitialPair {
    size_t ref_index = 0;             // in pending_
    int ref_frame = 0, frame = 0;     // in frames_
    std::vector<cv::DMatch> matches;  // query = keypoint of the reference, train = keypoint of the current frame
    geometry::TwoViewResult two_view;
  };

  // Per frame (visual_odometry.cc).
  void CheckFrameSize(const Frame& frame);
  Features Detect(const cv::Mat& gray);
  std::vector<std::vector<cv::DMatch>> Knn(const cv::Mat& query, const cv::Mat& train);
  FrameStatus ProcessWhileInitialising(const Features& features, const FrameResult& result);
  FrameStatus ProcessTracking(const Frame& frame, const Features& features, FrameResult result);
  void RecordLostFrame(const Frame& frame, const Tracked& tracked, FrameResult result);
  void AdvanceMotionModel(const Tracked& tracked, int frame_index);
  void SetReference(FrameResult* result);

  // Initialisation (vo_initialisation.cc).
  bool TryInitialise(const Features& features, int frame);
  InitialPair EstimateInitialPair(size_t ref_index, const Features& features, int frame);
  std::vector<cv::DMatch> MatchUngated(const Features& query, const Features& train);
  geometry::TwoViewResult EstimateRelativePose(const Features& ref, const Features& current,
                                               const std::vector<cv::DMatch>& matches);
  std::string DescribeInitialPair(const InitialPair& pair) const;
  void RestartInitialisationFromLastFrame();
  bool InitialiseFrom(const InitialPair& pair, const Features& features);
  void AddInitialKeyframes(const InitialPair& pair, const Features& features);
  int AddInitialPoints(const InitialPair& pair, int first_keyframe);
  void MarkInitialReference(const InitialPair& pair, int first_keyframe);
  void PoseFramesBetweenInitialPair(size_t ref_index, int first_keyframe);
  void PoseSkippedFrames(int first_keyframe);
  void RecordLateTrackedFrame(FrameResult* result, const Tracked& tracked, int reference_keyframe) const;
  void StartTrackingAfterInitialisation(const InitialPair& pair, int first_keyframe, int created);
  void StartNewSegment(int frame_index);

  // Tracking against the map (vo_tracking.cc).
  Tracked TrackFrame(const Frame& frame, const Features& features);
  Tracked TrackLocalMap(const Features& features);
  void Relocalise(const Frame& frame, const Features& features, Tracked* tracked);
  std::vector<int> LocalPoints() const;
  std::vector<int> RelocalisationPoints() const;
  MapSearch SearchMap(const Features& features, const std::vector<int>& points, const Pose* predicted, double radius);
  void SearchCell(const Features& features, const std::vector<int>& points, const std::vector<int>& queries,
                  const std::vector<int>& train, MapSearch* search);
  // radius <= 0: no gate (no motion prior).
  Tracked TrackWith(const Features& features, const MapSearch& search, const Pose& predicted, double radius);
  Tracked SolvePose(const Features& features, const std::vector<cv::DMatch>& matches, const std::vector<int>& candidates);
  int ClassifyMatches(const Features& features, const std::vector<cv::DMatch>& matches, const std::vector<int>& candidates,
                      Tracked* tracked) const;

  // Keyframes: when, what they add, the local bundle adjustment (vo_keyframe.cc).
  bool NeedsKeyframe(int frame_index, const Tracked& tracked) const;
  // Baseline between two poses over the median depth of the given map points seen from `pose`.
  double BaselineRatio(const Pose& pose, const Pose& keyframe, const std::vector<int>& point_of) const;
  void InsertKeyframe(const Features& features, const Tracked& tracked, int frame);
  int AddKeyframe(const Features& features, const Tracked& tracked, int frame);
  int TriangulateWith(int new_kf, int old_kf);
  std::vector<cv::DMatch> MatchAlongEpipolarLines(int new_kf, int old_kf, const std::vector<int>& new_keypoints,
                                                  const std::vector<int>& old_keypoints);
  int AddTriangulatedPoints(int new_kf, int old_kf, const std::vector<int>& new_keypoints,
                            const std::vector<int>& old_keypoints, const std::vector<cv::DMatch>& matches);
  void RunLocalBundleAdjustment();

  // Map maintenance at a new keyframe (vo_fusion.cc, vo_culling.cc).
  int FuseLocalPoints(int keyframe);
  int CullUnconfirmedPoints(int keyframe);

  Camera camera_;
  VisualOdometryOptions options_;
  FrontEnd front_end_;
  Map map_;
  StageTimer timer_;
  std::vector<FrameResult> frames_;
  std::vector<std::string> events_;
  bool initialised_ = false, failed_ = false;
  int lost_run_ = 0;
  int segment_ = 0;
  int segment_first_keyframe_ = 0;     // keyframes of older segments are neither searched nor adjusted
  // Carried over a re-initialisation: the pose and per-frame motion before the loss, and how many frames ago.
  bool has_anchor_ = false;
  Pose anchor_pose_, anchor_velocity_;
  int anchor_frame_index_ = 0;
  GateStats gate_stats_;
  std::vector<Pending> pending_;
  // Frames of this segment dropped from pending_ (degenerate pairs): posed against the map after initialisation.
  std::vector<Pending> skipped_;
  Pose last_pose_, velocity_;
  bool has_velocity_ = false;
  std::vector<int> last_point_of_;
  int last_keyframe_tracked_ = 0;
  Features last_features_;
  std::vector<int> last_frame_point_of_;
};

}  // namespace covis::sfm
