#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "sw/recognize/cloud.h"
#include "sw/recognize/correspondence_search.h"
#include "sw/recognize/shot_features.h"

namespace covis {

enum class Grouping { kHough, kGeometricConsistency };

// Correspondence grouping (PCL's tutorial pipeline): normals, uniform-sampling keypoints, SHOT352, nearest-neighbour
// correspondences, Hough 3-D voting on BOARD reference frames (or geometric consistency), pose per instance,
// optional ICP. Defaults are the tutorial's parameters (../shared/reference/opencv-exactness.md).
struct RecognizerOptions {
  ShotOptions model = ShotOptions::TutorialModel();
  ShotOptions scene = ShotOptions::TutorialScene();
  float max_descriptor_distance_sq = 0.25f;  // keep a correspondence when its squared SHOT distance is below
  double rf_radius = 0.015;                  // BOARD reference-frame radius (Hough only)
  Grouping grouping = Grouping::kHough;
  double cg_size = 0.01;       // Hough bin size / GC consensus size
  double cg_threshold = 5.0;   // Hough vote / GC cluster size threshold
  bool hough_interpolation = true;
  // Resolution-relative mode: every radius above (sampling, SHOT, reference frame, cg_size) is in units of the
  // model's resolution (mean nearest-neighbour distance) instead of metres, as the tutorial's --algorithm ... -r.
  bool use_cloud_resolution = false;
  bool icp = false;                  // refine each instance's pose with ICP (model cloud onto scene cloud)
  int icp_max_iterations = 5;
  double icp_max_distance = 0.005;   // ICP correspondence distance [m]
  std::string search = "flann";      // CorrespondenceSearch backend (when Recognize is not given one)

  void Check() const;  // throws InputError naming the bad value

  static RecognizerOptions Tutorial();  // == RecognizerOptions{}
  // PCL's own unit test (test/test_recognition_cg.cpp): sampling 0.005 / 0.02, SHOT 0.015; Hough bin 0.03 threshold
  // 10, or GC size 0.001 threshold 25.
  static RecognizerOptions PclUnitTest(Grouping grouping);
};

struct RecognizedInstance {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // model -> scene
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  int correspondences = 0;
  // PCL unit test's error: RMS over every model point, placed with (R, t), of the distance to its nearest scene point.
  double rms = 0;
  // RMS of ||R m + t - s|| over the instance's keypoint correspondences (m, s).
  double keypoint_rms = 0;
  bool icp_refined = false;
  double icp_fitness = 0;  // PCL's ICP fitness score (mean squared distance) when refined
};

// Host CPU time of each stage [ms]: CPU time of this process, all threads summed (so a stage on N busy threads
// counts N times its elapsed time); the CubeSat reference's columns. wall_total is the elapsed time of the call.
struct StageTimes {
  double resolution = 0;  // model resolution (resolution-relative mode only)
  double model_normals = 0, scene_normals = 0;  // include building the cloud's kd-tree (reused by later stages)
  double model_sampling = 0, scene_sampling = 0;
  double model_descriptors = 0, scene_descriptors = 0;
  double search = 0;
  double reference_frames = 0;  // BOARD, model + scene (Hough only); part of `clustering`
  double grouping = 0;          // Hough / GC recognize(); part of `clustering`
  double clustering = 0;        // reference_frames + grouping
  double icp = 0;
  double rms = 0;               // the error measure above (not part of the seed's pipeline, not in `total`)
  double total = 0;             // sum of the pipeline stages (resolution .. icp)
  double wall_total = 0;        // elapsed (wall) time of the whole Recognize call, rms included
  std::optional<double> search_fabric_ms;  // simulated fabric time of the search (accelerator backends)
  std::optional<double> fabric_clock_mhz;
};

struct RecognitionResult {
  std::size_t model_points = 0, scene_points = 0;
  int model_keypoints = 0, scene_keypoints = 0;
  int model_finite_descriptors = 0, scene_finite_descriptors = 0;
  int correspondences = 0;
  double model_resolution = 0;  // set in resolution-relative mode
  std::string search_backend;
  std::vector<RecognizedInstance> instances;
  StageTimes times;
};

// Runs the pipeline. `search` overrides options.search when given (so callers can keep one backend, e.g. an
// accelerator twin, across runs). Throws InputError for bad options or empty clouds.
RecognitionResult Recognize(const Cloud& model, const Cloud& scene, const RecognizerOptions& options,
                            CorrespondenceSearch* search = nullptr);

// Scene (its own colours, or grey) plus the model placed at each instance's pose (red, green, blue, ... per
// instance), for viewing the result.
void SaveRecognitionPly(const std::filesystem::path& path, const Cloud& model, const Cloud& scene,
                        const RecognitionResult& result);

// Rotation angle [rad] of R and translation norm of t: the distance of a pose from the identity.
double RotationAngle(const Eigen::Matrix3d& R);

}  // namespace covis
