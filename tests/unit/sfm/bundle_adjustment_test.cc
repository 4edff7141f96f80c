#include "sw/sfm/bundle_adjustment.h"

#include "sw/core/error.h"

#include <algorithm>
#include <random>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

namespace covis::sfm {
namespace {

// Three keyframes 1 m apart looking at 200 points 5-15 m ahead, observations exact; the structure is then
// perturbed (each point and the last two poses off by a few centimetres).
struct Problem {
  Camera camera;
  Map map;
  std::vector<Pose> truth;
};

Problem MakeProblem(unsigned seed) {
  Problem p;
  p.camera.fx = p.camera.fy = 700;
  p.camera.cx = 320;
  p.camera.cy = 240;
  p.camera.width = 640;
  p.camera.height = 480;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1), depth(5, 15);
  std::normal_distribution<double> jitter(0, 0.03);
  for (int k = 0; k < 3; ++k) {
    Pose pose;
    pose.R = Eigen::AngleAxisd(0.02 * k, Eigen::Vector3d::UnitY()).toRotationMatrix();
    pose.t = -pose.R * Eigen::Vector3d(0.1 * k, 0, 1.0 * k);  // centre (0.1k, 0, k)
    p.truth.push_back(pose);
    Keyframe kf;
    kf.frame = k;
    kf.pose = pose;
    p.map.keyframes.push_back(kf);
  }
  for (int i = 0; i < 200; ++i) {
    const double z = depth(rng) + 2;
    const Eigen::Vector3d X(u(rng) * 0.4 * z, u(rng) * 0.3 * z, z);
    const int id = p.map.AddPoint(X + Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng)));
    for (int k = 0; k < 3; ++k) {
      Keyframe& kf = p.map.keyframes[k];
      const Eigen::Vector3d c = kf.pose.Apply(X);
      kf.features.pixels.emplace_back(static_cast<float>(700 * c.x() / c.z() + 320), static_cast<float>(700 * c.y() / c.z() + 240));
      cv::KeyPoint kp;
      kp.octave = 0;
      kf.features.keypoints.push_back(kp);
      kf.features.descriptors.push_back(cv::Mat::zeros(1, 32, CV_8U));
      kf.point_of.push_back(-1);
      p.map.Observe(id, k, static_cast<int>(kf.point_of.size()) - 1);
    }
  }
  for (int k = 1; k < 3; ++k) p.map.keyframes[k].pose.t += Eigen::Vector3d(jitter(rng), jitter(rng), jitter(rng));
  return p;
}

// Without keyframes outside the window, min_fixed_poses = 2 holds the two oldest: position, rotation and scale are
// all fixed, so the third pose converges to the truth in absolute terms (not only up to a similarity).
TEST(BundleAdjustment, TwoFixedPosesFixTheScaleGauge) {
  Problem p = MakeProblem(3);
  p.map.keyframes[1].pose = p.truth[1];  // the held poses are the reference frame of the solution
  BundleAdjustmentOptions o;
  o.min_fixed_poses = 2;
  o.max_iterations = 30;
  const BundleAdjustmentReport r = LocalBundleAdjust(&p.map, {0, 1, 2}, p.camera, o, 1.2f);
  EXPECT_EQ(r.fixed_poses, 2);
  EXPECT_LT(r.final_rms_px, 0.05);
  EXPECT_EQ((p.map.keyframes[0].pose.t - p.truth[0].t).norm(), 0.0);
  EXPECT_EQ((p.map.keyframes[1].pose.t - p.truth[1].t).norm(), 0.0);
  EXPECT_LT((p.map.keyframes[2].pose.Center() - p.truth[2].Center()).norm(), 1e-3);
}

// One fixed pose leaves the scale free: that is what min_fixed_poses = 1 reports, and the window is never fully
// fixed whatever is asked for.
TEST(BundleAdjustment, FixedPosesAreCountedAndNeverTheWholeWindow) {
  for (int want : {1, 2, 5}) {
    Problem p = MakeProblem(4);
    BundleAdjustmentOptions o;
    o.min_fixed_poses = want;
    const BundleAdjustmentReport r = LocalBundleAdjust(&p.map, {0, 1, 2}, p.camera, o, 1.2f);
    EXPECT_EQ(r.fixed_poses, std::min(want, 2)) << want;
  }
  BundleAdjustmentOptions bad;
  bad.min_fixed_poses = 0;
  EXPECT_THROW(bad.Check(), InputError);
}

}  // namespace
}  // namespace covis::sfm
