// Linear vs optimal depth: on pairs with known geometry, the depth error of linear (DLT) triangulation next
// to the optimal (Hartley–Zisserman) correction. Prints the table docs/benchmarks.md quotes.
#include <cstdio>
#include <numeric>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/image_io.h"
#include "sw/eval/trajectory.h"
#include "sw/geometry/triangulation.h"
#include "sw/sfm/camera.h"

namespace covis::geometry {
namespace {

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

// Forward motion of 0.5 m with 2 degrees of yaw, points 3-30 m ahead, pixel noise sigma.
TEST(TwoViewDepth, LinearAndOptimalOnSyntheticPairs) {
  const double f = 700;
  std::printf("| pair | noise (px) | points | median rel. depth error linear | optimal | mean abs error linear (m) | optimal (m) |\n");
  for (double sigma : {0.5, 1.0, 2.0}) {
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> u(-1, 1), depth(3, 30);
    std::normal_distribution<double> noise(0, sigma / f);
    Eigen::Matrix<double, 3, 4> P0 = Eigen::Matrix<double, 3, 4>::Zero(), P1;
    P0.leftCols<3>().setIdentity();
    const Eigen::Matrix3d R = Eigen::AngleAxisd(2 * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Eigen::Vector3d t = -R * Eigen::Vector3d(0.1, 0, 0.5);
    P1 << R, t;
    std::vector<Eigen::Vector3d> X;
    std::vector<Eigen::Vector2d> x0, x1;
    for (int i = 0; i < 2000; ++i) {
      const double z = depth(rng);
      const Eigen::Vector3d p(u(rng) * 0.8 * z, u(rng) * 0.25 * z, z);
      X.push_back(p);
      x0.push_back(p.hnormalized() + Eigen::Vector2d(noise(rng), noise(rng)));
      x1.push_back((R * p + t).hnormalized() + Eigen::Vector2d(noise(rng), noise(rng)));
    }
    std::vector<double> rel[2], abs_err[2];
    int k = 0;
    for (TriangulationMethod m : {TriangulationMethod::kLinear, TriangulationMethod::kOptimal}) {
      const auto Y = Triangulate(P0, P1, x0, x1, m);
      for (size_t i = 0; i < X.size(); ++i) {
        const double e = Y[i].allFinite() ? std::abs(Y[i].z() - X[i].z()) : 1e9;
        rel[k].push_back(e / X[i].z());
        abs_err[k].push_back(std::min(e, 100.0));
      }
      ++k;
    }
    const double ml = Median(rel[0]), mo = Median(rel[1]);
    const double al = std::accumulate(abs_err[0].begin(), abs_err[0].end(), 0.0) / X.size();
    const double ao = std::accumulate(abs_err[1].begin(), abs_err[1].end(), 0.0) / X.size();
    std::printf("| synthetic 0.5 m forward | %.1f | %zu | %.4f | %.4f | %.3f | %.3f |\n", sigma, X.size(), ml, mo, al, ao);
    // Measured: the two agree to first order in depth (the correction moves each point by a fraction of the noise);
    // optimal is the ML estimate of the image points, not of depth, and its mean depth error is not smaller here.
    EXPECT_LE(mo, ml * 1.01);
    EXPECT_LE(ml, mo * 1.01);
  }
}

// KITTI frames 0 and 2 with the ground-truth poses (metric): ORB matches that satisfy the true epipolar geometry,
// triangulated both ways. KITTI has no ground-truth depth, so the measure is the mean reprojection error in the two
// views (pixels) — the geometric error the optimal method minimises by construction.
TEST(TwoViewDepth, KittiPairWithGroundTruthPoses) {
  const auto dir = FindDataFile("kitti07-mini");
  if (!dir) GTEST_SKIP() << "kitti07-mini not found under " << DataDir();
  const sfm::Camera cam = sfm::ReadKittiCalib(*dir / "calib.txt");
  const eval::Trajectory gt = eval::ReadKitti(*dir / "poses.txt", *dir / "times.txt");
  const cv::Mat im[3] = {LoadGray8(*dir / "image_0/000000.png"), LoadGray8(*dir / "image_0/000001.png"),
                         LoadGray8(*dir / "image_0/000002.png")};
  auto orb = cv::ORB::create(2000);
  std::vector<cv::KeyPoint> k0, k2;
  cv::Mat d0, d2;
  orb->detectAndCompute(im[0], cv::noArray(), k0, d0);
  orb->detectAndCompute(im[2], cv::noArray(), k2, d2);
  std::vector<std::vector<cv::DMatch>> knn;
  cv::BFMatcher(cv::NORM_HAMMING).knnMatch(d0, d2, knn, 2);
  // World-to-camera of the three frames (poses.txt is camera-to-world).
  auto P = [&](int i) {
    const Eigen::Isometry3d cw = gt[i].pose.inverse();
    Eigen::Matrix<double, 3, 4> m;
    m << cw.linear(), cw.translation();
    return m;
  };
  const Eigen::Matrix3d E = EssentialFromPoses(P(0), P(2));
  std::vector<Eigen::Vector2d> a, b;
  for (const auto& m : knn) {
    if (m.size() < 2 || m[0].distance > 0.8 * m[1].distance || m[0].distance > 64) continue;
    const Eigen::Vector2d p = cam.Normalize(k0[m[0].queryIdx].pt), q = cam.Normalize(k2[m[0].trainIdx].pt);
    const Eigen::Vector3d l = E * p.homogeneous();
    if (std::abs(q.homogeneous().dot(l)) / l.head<2>().norm() * cam.fx > 1.5) continue;  // off the true epipolar line
    a.push_back(p);
    b.push_back(q);
  }
  ASSERT_GT(a.size(), 200u);
  std::vector<double> err[2];
  int k = 0;
  for (TriangulationMethod m : {TriangulationMethod::kLinear, TriangulationMethod::kOptimal}) {
    const auto X = Triangulate(P(0), P(2), a, b, m);
    std::vector<double> e;
    for (size_t i = 0; i < X.size(); ++i) {
      if (!X[i].allFinite()) continue;
      const Eigen::Vector3d c0 = P(0).leftCols<3>() * X[i] + P(0).col(3), c2 = P(2).leftCols<3>() * X[i] + P(2).col(3);
      if (c0.z() <= 0 || c2.z() <= 0) continue;
      e.push_back(cam.fx * 0.5 * ((c0.hnormalized() - a[i]).norm() + (c2.hnormalized() - b[i]).norm()));
    }
    err[k++] = e;
  }
  std::printf("| KITTI 07 frames 0-2, GT poses | - | %zu | reprojection median linear %.4f px | optimal %.4f px |\n", a.size(),
              Median(err[0]), Median(err[1]));
  EXPECT_LE(Median(err[1]), Median(err[0]) * 1.001);
}

}  // namespace
}  // namespace covis::geometry
