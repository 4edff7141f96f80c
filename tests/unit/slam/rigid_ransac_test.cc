#include "sw/slam/rigid_ransac.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "sw/slam/depth_noise.h"
#include "sw/slam/rigid_refinement.h"

namespace covis::slam {
namespace {

double AngleDeg(const Eigen::Matrix3d& r) { return Eigen::AngleAxisd(r).angle() * 180.0 / M_PI; }

Eigen::Isometry3d Motion() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(10.0 * M_PI / 180.0, Eigen::Vector3d(0.2, 1.0, 0.1).normalized()).toRotationMatrix();
  t.translation() = Eigen::Vector3d(0.15, -0.05, 0.08);
  return t;
}

struct Correspondences {
  std::vector<Eigen::Vector3d> source, target;
  std::vector<bool> outlier;
};

// Points 1-3 m in front of a camera, moved by `motion` with isotropic noise `sigma`; a fraction replaced by points
// drawn anywhere in the same volume.
Correspondences Make(int n, double outlier_fraction, double sigma, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> xy(-1.0, 1.0), z(1.0, 3.0), u(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, sigma);
  Correspondences c;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p(xy(rng), xy(rng), z(rng));
    c.source.push_back(p);
    const bool out = u(rng) < outlier_fraction;
    c.outlier.push_back(out);
    c.target.push_back(out ? Eigen::Vector3d(xy(rng), xy(rng), z(rng)) : Motion() * p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  return c;
}

TEST(RigidRansac, RecoversTheMotionFromCorrespondencesWithFortyPercentOutliers) {
  const Correspondences c = Make(300, 0.4, 0.003, 7);
  const RigidEstimate e = EstimateRigidRansac(c.source, c.target, RigidRansacOptions{});
  ASSERT_TRUE(e.valid);
  EXPECT_LT(AngleDeg(Motion().rotation().transpose() * e.transform.rotation()), 0.2);
  EXPECT_LT((e.transform.translation() - Motion().translation()).norm(), 0.004);
  int true_inliers = 0, kept_outliers = 0;
  for (const int i : e.inliers) {
    true_inliers += !c.outlier[static_cast<size_t>(i)];
    kept_outliers += c.outlier[static_cast<size_t>(i)];
  }
  int all_inliers = 0;
  for (const bool o : c.outlier) all_inliers += !o;
  EXPECT_GE(true_inliers, all_inliers * 99 / 100);  // 3 mm noise is far inside the 3 cm threshold
  EXPECT_LE(kept_outliers, 2);                      // a random point rarely lands within 3 cm of the right place
  EXPECT_LT(e.iterations, RigidRansacOptions{}.max_iterations);  // the adaptive stop ended the search early
}

TEST(RigidRansac, FindsNoMotionInUnrelatedPointsOrTooFewOfThem) {
  const Correspondences unrelated = Make(300, 1.0, 0.0, 3);
  EXPECT_FALSE(EstimateRigidRansac(unrelated.source, unrelated.target, RigidRansacOptions{}).valid);
  const Correspondences few = Make(15, 0.0, 0.001, 3);  // fewer than min_inliers
  EXPECT_FALSE(EstimateRigidRansac(few.source, few.target, RigidRansacOptions{}).valid);
}

TEST(RigidRansac, IsDeterministicForOneSeedAndChecksItsOptions) {
  const Correspondences c = Make(200, 0.5, 0.005, 11);
  const RigidEstimate a = EstimateRigidRansac(c.source, c.target, RigidRansacOptions{});
  const RigidEstimate b = EstimateRigidRansac(c.source, c.target, RigidRansacOptions{});
  EXPECT_EQ(a.inliers, b.inliers);
  EXPECT_TRUE(a.transform.isApprox(b.transform, 0.0));
  RigidRansacOptions bad;
  bad.inlier_threshold = 0;
  EXPECT_THROW(bad.Check(), InputError);
  bad = {};
  bad.min_inliers = 2;
  EXPECT_THROW(bad.Check(), InputError);
  EXPECT_THROW(EstimateRigidRansac(c.source, {}, RigidRansacOptions{}), InputError);
}

// Kinect-like points: lateral noise of a pixel, axial noise 1.425e-3 z^2, both frames.
struct NoisyScene {
  std::vector<Eigen::Vector3d> source, target;
  std::vector<Eigen::Matrix3d> source_cov, target_cov;
};

NoisyScene MakeNoisy(int n, uint64_t seed) {
  const PinholeIntrinsics k;
  const DepthNoiseModel model;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uu(40, 600), vv(40, 440), zz(1.0, 4.0);
  std::normal_distribution<double> g(0, 1);
  NoisyScene s;
  const auto noisy = [&](const Eigen::Vector3d& p, Eigen::Matrix3d* cov) {
    *cov = model.PointCovariance(p, k, 1.0);
    const Eigen::Matrix3d l = cov->llt().matrixL();
    return Eigen::Vector3d(p + l * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  };
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = zz(rng) * k.Ray(uu(rng), vv(rng));  // in the source frame
    Eigen::Matrix3d cs, ct;
    s.source.push_back(noisy(p, &cs));
    s.target.push_back(noisy(Motion() * p, &ct));
    s.source_cov.push_back(cs);
    s.target_cov.push_back(ct);
  }
  return s;
}

TEST(RigidRefinement, NoiseWeightedMotionBeatsTheClosedFormAndItsInformationMatchesTheScatter) {
  std::vector<int> all(150);
  for (int i = 0; i < 150; ++i) all[static_cast<size_t>(i)] = i;
  double horn_error = 0, refined_error = 0;
  Matrix6d scatter = Matrix6d::Zero(), predicted = Matrix6d::Zero();
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    const NoisyScene s = MakeNoisy(150, 100 + static_cast<uint64_t>(t));
    const Eigen::Isometry3d horn = AlignRigid(s.source, s.target, all);
    const RefinedMotion r = RefineRigidMotion(s.source, s.source_cov, s.target, s.target_cov, all, horn, {});
    horn_error += (horn.translation() - Motion().translation()).squaredNorm();
    refined_error += (r.transform.translation() - Motion().translation()).squaredNorm();
    const Vector6d d = LogSe3(r.transform * Motion().inverse());  // the error in the information's tangent
    scatter += d * d.transpose();
    predicted += r.information.inverse();
  }
  EXPECT_LT(refined_error, 0.8 * horn_error);
  // The information is the inverse covariance of the estimate: over the trials the scatter matches it per axis
  // within a factor of 1.5 (the variance factor only ever inflates the prediction).
  for (int i = 0; i < 6; ++i) {
    const double ratio = scatter(i, i) / predicted(i, i);
    EXPECT_GT(ratio, 1 / 1.5) << "axis " << i;
    EXPECT_LT(ratio, 1.5) << "axis " << i;
  }
}

TEST(RigidRefinement, ExpAndLogAreInverse) {
  Vector6d d;
  d << 0.1, -0.2, 0.05, 0.3, -0.1, 0.2;
  EXPECT_LT((LogSe3(ExpSe3(d)) - d).norm(), 1e-12);
  EXPECT_THROW(RefineRigidMotion({}, {}, {}, {}, {0, 1}, Eigen::Isometry3d::Identity(), {}), InputError);
}

}  // namespace
}  // namespace covis::slam
