#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "sw/recognize/cloud.h"

namespace covis {

// Parameters of the descriptor front end of correspondence grouping: k-neighbourhood normals, uniform-sampling
// keypoints, SHOT352 descriptors (Tombari et al.) at the keypoints over the whole cloud.
struct ShotOptions {
  int normal_k = 10;              // neighbours per normal (PCL tutorial: 10)
  double sampling_radius = 0.01;  // uniform-sampling voxel size [m] (tutorial: model 0.01, scene 0.03)
  double shot_radius = 0.02;      // SHOT support radius [m] (tutorial: 0.02)
  int threads = 0;                // OpenMP threads for normals and SHOT; 0 = one per core
  // For a cloud loaded from an organised file (Cloud::pixels set): find the normals' k neighbours in the image grid
  // (pcl::search::OrganizedNeighbor, what PCL's tutorial gets by loading the organised scene) instead of the kd-tree.
  // Several times faster on a 640 x 480 frame; the neighbours can differ from the exact 3-D k-NN near depth edges.
  bool organized_normals = true;
  // Estimate SHOT's reference frames outside PCL's SHOTEstimation on the shared kd-tree and answer the descriptor's
  // radius searches from theirs (PCL's own route builds a second tree over the surface and searches every
  // neighbourhood twice). Same estimator, radius and neighbours; only the neighbour order can differ, which moves
  // descriptor values in their last bits.
  bool share_neighbourhoods = true;
  void Check() const;             // throws InputError naming the bad value

  static ShotOptions TutorialModel();  // 10 / 0.01 / 0.02
  static ShotOptions TutorialScene();  // 10 / 0.03 / 0.02
};

// Keypoints and their SHOT352 descriptors, row i of `descriptors` describing keypoints[i].
struct ShotFeatures {
  static constexpr int kDims = 352;
  std::vector<Eigen::Vector3f> keypoints;
  cv::Mat descriptors;           // CV_32F, keypoints.size() x 352; a row PCL could not compute holds NaN
  std::vector<std::uint8_t> finite;  // finite[i] = 1 when every value of row i is finite (these are the usable ones)

  int Count() const { return static_cast<int>(keypoints.size()); }
  int FiniteCount() const;
  // The finite rows only (a copy), and optionally their row numbers in `descriptors`.
  cv::Mat FiniteDescriptors(std::vector<int>* rows = nullptr) const;
};

// The SHOT352 keypoints and descriptors of `cloud` with `options` (the same code path the recognition pipeline uses).
ShotFeatures ComputeShotFeatures(const Cloud& cloud, const ShotOptions& options);

// LoadCloud(path) then ComputeShotFeatures. E.g. the tutorial's model and scene descriptors:
//   ComputeShotFeatures(data / "pcl/milk.pcd", ShotOptions::TutorialModel())                      (~730 rows)
//   ComputeShotFeatures(data / "pcl/milk_cartoon_all_small_clorox.pcd", ShotOptions::TutorialScene()) (~3700 rows)
ShotFeatures ComputeShotFeatures(const std::filesystem::path& cloud_file, const ShotOptions& options);

}  // namespace covis
