// The two real RGB-D frames (TUM depth scale) through the pipeline, checked against an independent estimate:
// OpenCV's own ORB, brute-force matching and PnP on frame 1's depth.
#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "sw/core/data_dir.h"
#include "sw/slam/rgbd_slam.h"
#include "tests/unit/slam/slam_test_support.h"

namespace covis::slam {
namespace {
namespace fs = std::filesystem;

constexpr double kFx = 520.9, kFy = 521.0, kCx = 325.1, kCy = 249.7;  // the pair's intrinsics (data README)

// x_1 = motion * x_2 from cv::ORB + cv::BFMatcher + cv::solvePnPRansac (frame 1's keypoints lifted with its depth).
Eigen::Isometry3d IndependentMotion(const fs::path& dir) {
  const cv::Mat g1 = cv::imread((dir / "1.png").string(), cv::IMREAD_GRAYSCALE), g2 = cv::imread((dir / "2.png").string(), cv::IMREAD_GRAYSCALE);
  const cv::Mat d1 = cv::imread((dir / "1_depth.png").string(), cv::IMREAD_UNCHANGED);
  cv::Ptr<cv::ORB> orb = cv::ORB::create(2000);
  std::vector<cv::KeyPoint> k1, k2;
  cv::Mat e1, e2;
  orb->detectAndCompute(g1, cv::noArray(), k1, e1);
  orb->detectAndCompute(g2, cv::noArray(), k2, e2);
  std::vector<cv::DMatch> matches;
  cv::BFMatcher(cv::NORM_HAMMING, true).match(e2, e1, matches);
  std::vector<cv::Point3f> object;
  std::vector<cv::Point2f> image;
  for (const cv::DMatch& m : matches) {
    const cv::Point2f p = k1[m.trainIdx].pt;
    const uint16_t z = d1.at<uint16_t>(cvRound(p.y), cvRound(p.x));
    if (z == 0) continue;
    const float zm = z / 5000.0f;
    object.emplace_back((p.x - kCx) * zm / kFx, (p.y - kCy) * zm / kFy, zm);
    image.push_back(k2[m.queryIdx].pt);
  }
  const cv::Mat k = (cv::Mat_<double>(3, 3) << kFx, 0, kCx, 0, kFy, kCy, 0, 0, 1);
  cv::Mat rvec, tvec;
  std::vector<int> inliers;
  cv::solvePnPRansac(object, image, k, cv::noArray(), rvec, tvec, false, 500, 2.0, 0.999, inliers);
  cv::Mat r;
  cv::Rodrigues(rvec, r);
  Eigen::Isometry3d two_from_one = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) two_from_one.linear()(i, j) = r.at<double>(i, j);
    two_from_one.translation()(i) = tvec.at<double>(i);
  }
  return two_from_one.inverse();
}

TEST(SlamRgbdPair, TwoRealFramesRegisterToTheMotionAnIndependentEstimateFinds) {
  const auto dir = FindDataFile("rgbd-pair");
  if (!dir) GTEST_SKIP() << "real data not found under " << DataDir();
  SlamOptions o;
  o.camera.color = {kFx, kFy, kCx, kCy, 640, 480};
  o.camera.depth = o.camera.color;
  o.front_end.accel.backend = accel::Backend::kOff;
  RgbdSlam slam(o);
  for (const char* n : {"1", "2"}) {
    RgbdEntry e;
    e.color = *dir / (std::string(n) + ".png");
    e.depth = *dir / (std::string(n) + "_depth.png");
    e.origin = n;
    slam.Process(LoadRgbdImages(e, o.camera), std::stod(n), n);
  }
  slam.Finish();
  ASSERT_EQ(slam.frames().size(), 2u);
  EXPECT_EQ(slam.frames()[1].status, FrameStatus::kTracked);
  EXPECT_GE(slam.frames()[1].best_inliers, 100);
  ASSERT_EQ(slam.graph().edges.size(), 1u);
  const Eigen::Isometry3d ours = slam.frames()[0].pose.inverse() * slam.frames()[1].pose;
  const Eigen::Isometry3d theirs = IndependentMotion(*dir);
  const double rot_deg = Eigen::AngleAxisd(ours.rotation().transpose() * theirs.rotation()).angle() * 180 / M_PI;
  const double trans = (ours.translation() - theirs.translation()).norm();
  std::printf("pair motion: ours t = (%.4f %.4f %.4f) m, %.3f deg apart from PnP, %.4f m apart\n", ours.translation().x(),
              ours.translation().y(), ours.translation().z(), rot_deg, trans);
  EXPECT_GT(ours.translation().norm(), 0.1);  // the pair is ~15 cm apart: a broken pipeline reports no motion
  // PnP's translation along the optical axis is the weaker part of the reference.
  EXPECT_LT(rot_deg, 0.5);
  EXPECT_LT(trans, 0.02);
}

}  // namespace
}  // namespace covis::slam
