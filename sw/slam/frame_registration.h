#pragma once

#include <functional>

#include <Eigen/Geometry>
#include <opencv2/features2d.hpp>

#include "sw/core/accel_stats.h"
#include "sw/slam/feature_lifting.h"
#include "sw/slam/rigid_ransac.h"
#include "sw/slam/rigid_refinement.h"

namespace covis::slam {

struct RegistrationOptions {
  double ratio = 0.8;     // Lowe's ratio test
  int max_hamming = 64;   // a quarter of the 256 bits: beyond it two ORB descriptors are unrelated
  RigidRansacOptions ransac;
  RigidRefinementOptions refinement;
  // Refine RANSAC's closed-form motion by the noise-weighted least squares (RefineRigidMotion); without it the
  // information is that of isotropic points at the inliers' mean depth noise.
  bool refine = true;
  void Check() const;
};

// The motion between two frames and what it cost.
struct Registration {
  bool ok = false;
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();  // x_reference = motion * x_current
  Matrix6d information = Matrix6d::Zero();                     // of `motion`, left-perturbation tangent
  int matches = 0, inliers = 0;
  double matching_seconds = 0, motion_seconds = 0;             // host CPU
  AccelRunStats matcher_run;                                   // where the descriptor search ran
};

// Matches the current frame's descriptors against the reference's (ratio test), estimates the rigid motion with
// RANSAC over 3-point samples on the matched 3-D points and refines it on the inliers.
Registration RegisterFrames(const LiftedFeatures& current, const LiftedFeatures& reference, cv::DescriptorMatcher& matcher,
                            const std::function<AccelRunStats()>& matcher_run, const RegistrationOptions& options);

}  // namespace covis::slam
