#include "sw/slam/frame_registration.h"

#include <chrono>

#include "sw/core/cpu_clock.h"
#include "sw/core/error.h"
#include "sw/slam/front_end.h"

namespace covis::slam {

void RegistrationOptions::Check() const {
  if (!(ratio > 0 && ratio <= 1)) throw InputError("registration: ratio must be in (0, 1]");
  if (max_hamming < 1 || max_hamming > 256) throw InputError("registration: max_hamming must be in [1, 256]");
  ransac.Check();
  refinement.Check();
}

namespace {

double Since(ProcessCpuClock::time_point t0) { return std::chrono::duration<double>(ProcessCpuClock::now() - t0).count(); }

// Information of a closed-form motion when no refinement ran: n isotropic points of variance s^2 spread like the
// inliers (the Hessian of sum |T x_i - y_i|^2 / s^2).
Matrix6d IsotropicInformation(const std::vector<Eigen::Vector3d>& moved, const std::vector<Eigen::Matrix3d>& cov_a,
                              const std::vector<Eigen::Matrix3d>& cov_b, const std::vector<int>& inliers) {
  Matrix6d h = Matrix6d::Zero();
  for (const int i : inliers) {
    const double var = (cov_a[static_cast<size_t>(i)].trace() + cov_b[static_cast<size_t>(i)].trace()) / 3.0;
    const Eigen::Vector3d p = moved[static_cast<size_t>(i)];
    Eigen::Matrix<double, 3, 6> j;
    j.leftCols<3>() << 0, p.z(), -p.y(), -p.z(), 0, p.x(), p.y(), -p.x(), 0;
    j.rightCols<3>().setIdentity();
    h += j.transpose() * j / var;
  }
  return h;
}

}  // namespace

Registration RegisterFrames(const LiftedFeatures& current, const LiftedFeatures& reference, cv::DescriptorMatcher& matcher,
                            const std::function<AccelRunStats()>& matcher_run, const RegistrationOptions& options) {
  Registration out;
  const auto t0 = ProcessCpuClock::now();
  const std::vector<cv::DMatch> matches =
      MatchDescriptors(matcher, current.descriptors, reference.descriptors, options.ratio, options.max_hamming);
  out.matching_seconds = Since(t0);
  if (matcher_run) out.matcher_run = matcher_run();
  out.matches = static_cast<int>(matches.size());

  const auto t1 = ProcessCpuClock::now();
  std::vector<Eigen::Vector3d> source, target;
  std::vector<Eigen::Matrix3d> source_cov, target_cov;
  for (const cv::DMatch& m : matches) {
    source.push_back(current.points[static_cast<size_t>(m.queryIdx)]);
    source_cov.push_back(current.covariances[static_cast<size_t>(m.queryIdx)]);
    target.push_back(reference.points[static_cast<size_t>(m.trainIdx)]);
    target_cov.push_back(reference.covariances[static_cast<size_t>(m.trainIdx)]);
  }
  const RigidEstimate estimate = EstimateRigidRansac(source, target, options.ransac);
  if (estimate.valid) {
    out.ok = true;
    out.inliers = static_cast<int>(estimate.inliers.size());
    if (options.refine) {
      const RefinedMotion refined =
          RefineRigidMotion(source, source_cov, target, target_cov, estimate.inliers, estimate.transform, options.refinement);
      out.motion = refined.transform;
      out.information = refined.information;
    } else {
      out.motion = estimate.transform;
      std::vector<Eigen::Vector3d> moved;
      for (const Eigen::Vector3d& s : source) moved.push_back(estimate.transform * s);
      out.information = IsotropicInformation(moved, source_cov, target_cov, estimate.inliers);
    }
  }
  out.motion_seconds = Since(t1);
  return out;
}

}  // namespace covis::slam
