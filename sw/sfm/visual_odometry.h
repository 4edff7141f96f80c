#pragma once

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
  geometry::TwoViewOptions two_view;
  BundleAdjustmentOptions bundle_adjustment;
  double search_radius_px = 15;        // guided matching window around a map point's predicted projection
  double wide_search_radius_px = 80;   // second try when the motion model was wrong
  int min_tracked = 30;                // fewer PnP inliers than this = tracking lost
  double pnp_reprojection_px = 3.0;
  int pnp_iterations = 200;
  int local_map_keyframes = 5;         // map points of the last N keyframes are searched in every frame
  int window_keyframes = 6;            // sliding window of the local bundle adjustment
  int max_keyframe_gap = 3;            // at most this many frames between keyframes
  // New map points between keyframes: linear DLT by default, because the bundle adjustment that follows
  // minimises the same reprojection error the optimal correction would (and costs less than cv::correctMatches).
  geometry::TriangulationMethod mapping_triangulation = geometry::TriangulationMethod::kLinear;
  // New keyframe when a frame tracks fewer than this fraction of the last keyframe's map points: half of the view
  // renewed means the newest structure must be triangulated before tracking starves.
  double keyframe_tracked_ratio = 0.5;
  double min_parallax_deg = 1.0;       // new points need this much angle between their two rays
  int max_init_frames = 40;            // give up initialising after this many frames
  int max_lost_frames = 5;             // consecutive lost frames before the run stops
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
};

class VisualOdometry {
 public:
  VisualOdometry(const Camera& camera, const VisualOdometryOptions& options);
  // Processes one frame; returns its status (kLost = this frame has no pose). Throws InputError for a frame whose
  // size differs from the calibration.
  FrameStatus Process(const Frame& frame);
  // Re-anchors every frame pose to the final (bundle-adjusted) pose of its reference keyframe.
  void Finish();

  bool failed() const { return failed_; }  // lost for more than max_lost_frames in a row: the run stopped
  const Map& map() const { return map_; }
  const std::vector<FrameResult>& frames() const { return frames_; }
  const StageTimer& timer() const { return timer_; }
  const std::vector<std::string>& events() const { return events_; }
  const FrontEnd& front_end() const { return front_end_; }
  // Matches of the last processed frame to map points (keypoint index -> map point), for visualisation.
  const Features& last_features() const { return last_features_; }

 private:
  struct Tracked {
    bool ok = false;
    Pose pose;
    std::vector<int> point_of;  // per keypoint of the frame
    int matches = 0, inliers = 0;
  };
  Features Detect(const cv::Mat& gray);
  bool TryInitialise(const Features& features, int frame);
  Tracked TrackLocalMap(const Features& features, const Pose& predicted, double radius, bool use_mask);
  Tracked SolvePose(const Features& features, const std::vector<cv::DMatch>& matches, const std::vector<int>& candidates);
  void InsertKeyframe(const Features& features, const Tracked& tracked, int frame);
  int TriangulateWith(int new_kf, int old_kf);
  void RunLocalBundleAdjustment();
  std::vector<int> LocalPoints() const;

  Camera camera_;
  VisualOdometryOptions options_;
  FrontEnd front_end_;
  Map map_;
  StageTimer timer_;
  std::vector<FrameResult> frames_;
  std::vector<std::string> events_;
  bool initialised_ = false, failed_ = false;
  int lost_run_ = 0;
  // Initialisation candidates: the reference frame and the frames after it.
  struct Pending {
    int frame;
    Features features;
  };
  std::vector<Pending> pending_;
  Pose last_pose_, velocity_;
  bool has_velocity_ = false;
  std::vector<int> last_point_of_;
  int last_keyframe_tracked_ = 0;
  Features last_features_;
};

}  // namespace covis::sfm
