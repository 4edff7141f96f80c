#pragma once
// Internal to sw/recognize: the PCL side of the descriptor front end, shared by ComputeShotFeatures and the
// recognition pipeline so both run the very same stages. Not for use outside this folder (it pulls in PCL).

#include <pcl/console/print.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

#include "sw/recognize/cloud.h"
#include "sw/recognize/shot_features.h"

namespace covis::recognize_detail {

// PCL reports per-point conditions (a keypoint without a valid SHOT frame, a corrupt file) on its console; covis
// reports them through results (non-finite descriptor rows) and InputError, so PCL is kept quiet meanwhile.
class QuietPcl {
 public:
  QuietPcl() : saved_(pcl::console::getVerbosityLevel()) { pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS); }
  ~QuietPcl() { pcl::console::setVerbosityLevel(saved_); }
  QuietPcl(const QuietPcl&) = delete;
  QuietPcl& operator=(const QuietPcl&) = delete;

 private:
  pcl::console::VERBOSITY_LEVEL saved_;
};

using PointT = pcl::PointXYZ;
using PclCloud = pcl::PointCloud<PointT>;

// Every product of the front end for one cloud, with the host CPU time of each stage.
struct FrontEnd {
  PclCloud::Ptr cloud;
  // One kd-tree over `cloud`, built once and shared by the normal, SHOT and reference-frame searches.
  pcl::search::KdTree<PointT>::Ptr tree;
  pcl::PointCloud<pcl::Normal>::Ptr normals;
  PclCloud::Ptr keypoints;
  pcl::PointCloud<pcl::SHOT352>::Ptr descriptors;
  double normals_ms = 0;      // kd-tree build + normal estimation
  double sampling_ms = 0;     // uniform sampling
  double descriptors_ms = 0;  // SHOT352 (with its reference frames)
  // SHOT's radius searches that ran on the tree, and those answered from the reference frames' searches
  // (ShotOptions::share_neighbourhoods; both 0 without it).
  uint64_t radius_searches = 0, radius_searches_reused = 0;
};

PclCloud::Ptr ToPcl(const Cloud& cloud);

// Normals, keypoints and descriptors of `cloud` with `options` (radii in the cloud's units).
FrontEnd RunFrontEnd(const Cloud& cloud, const ShotOptions& options);

// Same, on a PCL cloud already converted. With `organized` (the source's grid: width, height, pixel of every point)
// and options.organized_normals, the normals are searched in the image grid.
struct OrganizedGrid {
  int width = 0, height = 0;
  const std::vector<std::int32_t>* pixels = nullptr;
};
FrontEnd RunFrontEnd(PclCloud::Ptr cloud, const ShotOptions& options, const OrganizedGrid& organized = {});
OrganizedGrid GridOf(const Cloud& cloud);

// Mean distance of each point to its nearest other point (PCL tutorial's computeCloudResolution).
double CloudResolution(const PclCloud::ConstPtr& cloud);

ShotFeatures ToShotFeatures(const FrontEnd& front);

struct IcpResult {
  bool converged = false;
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();  // refined model -> scene pose (the initial one if not converged)
  double fitness = 0;                                  // PCL's fitness score within max_distance
};

// ICP of `model` placed at `pose` onto the scene cloud, searching the scene's kd-tree.
IcpResult RefineIcp(const PclCloud& model, const FrontEnd& scene, const Eigen::Matrix4f& pose, int max_iterations,
                    double max_distance);

}  // namespace covis::recognize_detail
