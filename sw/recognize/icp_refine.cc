// ICP refinement of a recognised instance, in its own translation unit: GCC 12 reports -Warray-bounds false
// positives inside Eigen's Umeyama and PCL's TransformationEstimationSVD (a 3-vector read as a 4-float packet that
// Eigen masks), which would otherwise show in the recognizer's build. The warning is silenced for this file only.
#pragma GCC diagnostic ignored "-Warray-bounds"

#include <pcl/common/transforms.h>
#include <pcl/registration/icp.h>

#include "sw/recognize/pcl_stages.h"

namespace covis::recognize_detail {

IcpResult RefineIcp(const PclCloud& model, const FrontEnd& scene, const Eigen::Matrix4f& pose, int max_iterations,
                    double max_distance) {
  PclCloud::Ptr placed(new PclCloud);
  pcl::transformPointCloud(model, *placed, pose);
  pcl::IterativeClosestPoint<PointT, PointT> icp;
  icp.setMaximumIterations(max_iterations);
  icp.setMaxCorrespondenceDistance(max_distance);
  icp.setInputTarget(scene.cloud);
  icp.setSearchMethodTarget(scene.tree, true);  // the scene's tree, not a rebuilt one
  icp.setInputSource(placed);
  PclCloud aligned;
  icp.align(aligned);
  IcpResult r;
  r.pose = pose;
  if (icp.hasConverged()) {
    r.converged = true;
    r.pose = icp.getFinalTransformation() * pose;
    r.fitness = icp.getFitnessScore(max_distance);
  }
  return r;
}

}  // namespace covis::recognize_detail
