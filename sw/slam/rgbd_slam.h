#pragma once

#include <deque>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "sw/eval/trajectory.h"
#include "sw/slam/depth_registration.h"
#include "sw/slam/feature_lifting.h"
#include "sw/slam/frame_registration.h"
#include "sw/slam/front_end.h"
#include "sw/slam/loop_candidates.h"
#include "sw/slam/occupancy_map.h"
#include "sw/slam/point_map.h"
#include "sw/slam/pose_graph.h"
#include "sw/slam/pose_graph_optimizer.h"
#include "sw/slam/rgbd_camera.h"
#include "sw/slam/rgbd_images.h"
#include "sw/slam/slam_stages.h"

namespace covis::slam {

struct MapOptions {
  double voxel = 0.01;               // map.ply: one point per 1 cm voxel
  int pixel_stride = 2;              // every second pixel of a keyframe (a 1 cm voxel spans 2.6 px at 1.5 m)
  double octomap_resolution = 0.05;  // map.bt leaf size (OctoMap's customary indoor resolution)
  void Check() const;
};

struct SlamOptions {
  RgbdCamera camera;
  FrontEndOptions front_end;
  LiftingOptions lifting;
  RegistrationOptions registration;
  PoseGraphOptions graph;
  LoopCandidateOptions loops;
  MapOptions map;
  int recent_frames = 3;    // every frame is registered against the last 3 frames (Endres et al.) ...
  int keyframe_window = 2;  // ... the 2 latest keyframes, and options.loops.count sampled older keyframes
  // A frame becomes a keyframe when it moved this far from the latest keyframe, or could not be registered with it.
  double keyframe_translation = 0.10;  // metres
  double keyframe_rotation_deg = 10;
  // When loop-closure candidates are sampled: for every frame that becomes a keyframe (and every frame that
  // registered against nothing, to relocalise it), or for every frame as Endres et al. do.
  enum class LoopSearch { kKeyframes, kEveryFrame };
  LoopSearch loop_search = LoopSearch::kKeyframes;
  uint64_t seed = 1;        // loop-candidate sampling
  void Check() const;
};

enum class FrameStatus {
  kTracked,   // registered against at least one earlier frame
  kLost,      // registered against none: posed at its predecessor's pose with a weak prior (tracking loss)
  // A re-sent capture (byte-identical to the predecessor's image), not registered:
  kSameDepth,  // the depth image repeats: the predecessor's pose (the depth camera's pose is that of its capture)
  kSameColor,  // only the colour image repeats: posed by interpolation between its neighbours at its stamp
};
const char* FrameStatusName(FrameStatus status);

struct FrameResult {
  int index = 0;
  double stamp = 0;
  std::string name;
  FrameStatus status = FrameStatus::kTracked;
  bool keyframe = false;
  int node = -1;          // pose-graph node (none for repeated frames)
  int detected = 0, lifted = 0;
  int registrations = 0;  // successful registrations (edges) with earlier frames
  int best_inliers = 0;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // T_world_depthcam after Finish()
};

struct LoopStats {
  int tested = 0;      // sampled older keyframes a frame was registered against
  int registered = 0;  // of those, registrations RANSAC accepted (loop-closure edges)
  int kept = 0;        // loop-closure edges the pose graph kept after pruning
};

// The RGB-D SLAM pipeline (after Endres et al., ICRA 2012): ORB features lifted to 3-D with a Kinect noise model,
// RANSAC rigid motion against recent frames, the latest keyframes and sampled older keyframes, an SE(3) pose graph
// optimised with Ceres and pruned of edges with large residuals, and a coloured point map and an OctoMap built from
// the keyframes at their optimised poses.
class RgbdSlam {
 public:
  explicit RgbdSlam(const SlamOptions& options);
  void Process(const RgbdImages& images, double stamp, const std::string& name);
  // Optimises the graph, poses every frame, builds the maps. Call once, after the last Process().
  void Finish();

  const std::vector<FrameResult>& frames() const { return frames_; }
  const PoseGraph& graph() const { return graph_; }
  const PoseGraphReport& graph_report() const { return graph_report_; }
  const StageTimer& timer() const { return timer_; }
  LoopStats loops() const;
  // How well colour and depth line up under the camera model, over the keyframes (CheckRegistration).
  RegistrationCheck registration() const;
  const FrontEnd& front_end() const { return front_end_; }
  int keyframes() const { return static_cast<int>(keyframes_.size()); }
  const std::vector<ColoredPoint>& map_points() const { return map_points_; }
  OccupancyMap& occupancy() { return *occupancy_; }
  eval::Trajectory Trajectory() const;  // every frame, after Finish()

 private:
  struct Stored {
    int frame = 0, node = 0;
    LiftedFeatures features;
  };
  // The steps of Process().
  bool IsResent(const RgbdImages& images, FrameResult* result);
  LiftedFeatures DetectAndLift(const RgbdImages& images, cv::Mat* depth_metres, cv::Mat* depth_in_color);
  // Registers against the recent frames and the latest keyframes, poses the frame from its strongest registration
  // (or marks it lost); true when the latest keyframe registered.
  bool RegisterWithLatest(const Stored& current, FrameResult* result);
  bool WantsKeyframe(const Stored& current, const FrameResult& result, bool latest_keyframe_registered) const;
  void AddKeyframe(const Stored& current, const RgbdImages& images, const cv::Mat& depth_metres, const cv::Mat& depth_in_color);
  bool IsRecent(int node) const;
  Registration Register(const LiftedFeatures& current, const Stored& reference);
  void AddEdge(int from, int to, EdgeKind kind, const Registration& r);
  void TestLoopCandidates(const Stored& current, FrameResult* result);
  void PoseRepeatedFrames();
  void BuildMaps();

  SlamOptions options_;
  FrontEnd front_end_;
  StageTimer timer_;
  PoseGraph graph_;
  PoseGraphReport graph_report_;
  std::vector<FrameResult> frames_;
  std::deque<Stored> recent_;
  std::vector<Stored> keyframes_;
  std::vector<std::vector<ColoredPoint>> keyframe_clouds_;
  cv::Mat last_color_, last_depth_;
  std::mt19937_64 rng_;
  int loop_tested_ = 0;
  RegistrationCheck registration_;  // sums over the keyframes
  std::vector<ColoredPoint> map_points_;
  std::unique_ptr<OccupancyMap> occupancy_;
  bool finished_ = false;
};

}  // namespace covis::slam
