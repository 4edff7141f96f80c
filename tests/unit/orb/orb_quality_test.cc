#include "sw/orb/orb_quality.h"

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/orb/orb.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

// ORB's quality criterion against cv::ORB on a subset (graf 1->3 at 1000 features, two KITTI pairs); the full table is
// printed by orb_quality (tests/bench/orb.cmake).
TEST(OrbQualityTest, GrafPairAtParityWithCvOrb) {
  const auto g1 = FindDataFile("oxford-graf/graf1.png");
  const auto g3 = FindDataFile("oxford-graf/graf3.png");
  const auto h = FindDataFile("oxford-graf/H1to3p");
  if (!g1 || !g3 || !h) GTEST_SKIP() << "real data not found under " << DataDir();
  const cv::Mat a = test::LoadGrayOrEmpty(*g1), b = test::LoadGrayOrEmpty(*g3);
  const cv::Matx33d H = LoadHomography(*h);
  auto ours = Orb::create(1000);
  auto theirs = cv::ORB::create(1000);
  const HomographyPairQuality q_ours = EvaluateHomographyPair(*ours, a, b, H);
  const HomographyPairQuality q_theirs = EvaluateHomographyPair(*theirs, a, b, H);
  std::cout << "[ info ] graf 1->3 correct matches: covis " << q_ours.correct << ", cv::ORB " << q_theirs.correct
            << "; homography error " << q_ours.homography_error_px << " vs " << q_theirs.homography_error_px << " px\n";
  EXPECT_GT(q_theirs.correct, 50) << "the protocol itself is broken";
  EXPECT_GE(q_ours.correct, 0.85 * q_theirs.correct);
  EXPECT_LE(q_ours.homography_error_px, std::max(3.0, 2 * q_theirs.homography_error_px));
}

TEST(OrbQualityTest, KittiRelativeRotationComparableToCvOrb) {
  const auto poses_path = FindDataFile("kitti07-mini/poses.txt");
  const auto f0 = FindDataFile("kitti07-mini/image_0/000040.png");
  const auto f5 = FindDataFile("kitti07-mini/image_0/000045.png");
  if (!poses_path || !f0 || !f5) GTEST_SKIP() << "real data not found under " << DataDir();
  const auto poses = LoadKittiPoses(*poses_path);
  ASSERT_GE(poses.size(), 160u);
  const cv::Matx33d K(707.0912, 0, 601.8873, 0, 707.0912, 183.1104, 0, 0, 1);
  const cv::Mat a = test::LoadGrayOrEmpty(*f0), b = test::LoadGrayOrEmpty(*f5);
  auto ours = Orb::create(2000);
  auto theirs = cv::ORB::create(2000);
  const auto r_true = KittiRelativeRotation(poses[40], poses[45]);
  const RelativePoseQuality q_ours = EvaluateRelativePose(*ours, a, b, K, r_true);
  const RelativePoseQuality q_theirs = EvaluateRelativePose(*theirs, a, b, K, r_true);
  std::cout << "[ info ] kitti 40->45 rotation error: covis " << q_ours.rotation_error_deg << " deg ("
            << q_ours.inliers << " inliers), cv::ORB " << q_theirs.rotation_error_deg << " deg (" << q_theirs.inliers
            << ")\n";
  EXPECT_LT(q_ours.rotation_error_deg, 1.0);
  EXPECT_GE(q_ours.inliers, 0.6 * q_theirs.inliers);
}

TEST(OrbQualityTest, HelpersRejectBadFiles) {
  EXPECT_THROW(LoadHomography("/nonexistent/H1to2p"), InputError);
  EXPECT_THROW(LoadKittiPoses("/nonexistent/poses.txt"), InputError);
  EXPECT_THROW(RowHammingHistogram(cv::Mat(2, 32, CV_8U), cv::Mat(3, 32, CV_8U)), InputError);
  cv::Mat a(2, 32, CV_8U, cv::Scalar(0)), b(2, 32, CV_8U, cv::Scalar(0));
  b.at<uint8_t>(1, 0) = 0x0F;
  const auto hist = RowHammingHistogram(a, b);
  EXPECT_EQ(hist[0], 1);
  EXPECT_EQ(hist[4], 1);
}

}  // namespace
}  // namespace covis
