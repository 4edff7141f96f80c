#include "sw/orb/orb.h"

#include <chrono>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"
#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

// Code written for any cv::Feature2D (here: the usual ORB matching recipe), unchanged for cv::ORB and covis::Orb.
struct GenericResult {
  size_t keypoints = 0;
  int descriptor_rows = 0;
  size_t good_matches = 0;
};
GenericResult GenericFeatureCode(const cv::Ptr<cv::Feature2D>& f, const cv::Mat& a, const cv::Mat& b) {
  std::vector<cv::KeyPoint> ka, kb;
  cv::Mat da, db;
  f->detect(a, ka);
  f->compute(a, ka, da);
  f->detectAndCompute(b, cv::noArray(), kb, db);
  cv::BFMatcher matcher(f->defaultNorm());
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(da, db, knn, 2);
  GenericResult r;
  r.keypoints = ka.size();
  r.descriptor_rows = da.rows;
  for (const auto& m : knn)
    if (m.size() == 2 && m[0].distance < 0.8f * m[1].distance) ++r.good_matches;
  return r;
}

TEST(OrbTest, DropInForCvOrbInGenericCode) {
  const auto graf1 = FindDataFile("oxford-graf/graf1.png");
  const auto graf2 = FindDataFile("oxford-graf/graf2.png");
  if (!graf1 || !graf2) GTEST_SKIP() << "real data not found under " << DataDir();
  const cv::Mat a = test::LoadGrayOrEmpty(*graf1), b = test::LoadGrayOrEmpty(*graf2);
  const GenericResult ours = GenericFeatureCode(Orb::create(1000), a, b);
  const GenericResult theirs = GenericFeatureCode(cv::ORB::create(1000), a, b);
  EXPECT_EQ(ours.descriptor_rows, static_cast<int>(ours.keypoints));
  EXPECT_NEAR(static_cast<double>(ours.keypoints), static_cast<double>(theirs.keypoints), 0.03 * theirs.keypoints);
  EXPECT_GE(ours.good_matches, 0.85 * theirs.good_matches);
  std::cout << "[ info ] graf1->2 ratio matches: covis " << ours.good_matches << ", cv::ORB " << theirs.good_matches
            << "\n";
}

TEST(OrbTest, PropertiesAndKeypointFields) {
  auto orb = Orb::create(500);
  EXPECT_EQ(orb->descriptorSize(), 32);
  EXPECT_EQ(orb->descriptorType(), CV_8U);
  EXPECT_EQ(orb->defaultNorm(), cv::NORM_HAMMING);
  EXPECT_EQ(orb->backendName(), "sw");
  const auto path = FindDataFile("opencv-box/box_in_scene.png");
  if (!path) GTEST_SKIP() << "real data not found under " << DataDir();
  const cv::Mat gray = test::LoadGrayOrEmpty(*path);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  orb->detectAndCompute(gray, cv::noArray(), kps, desc);
  ASSERT_FALSE(kps.empty());
  ASSERT_EQ(desc.rows, static_cast<int>(kps.size()));
  ASSERT_EQ(desc.type(), CV_8UC1);
  const auto& golden = orb->lastFeatures();
  for (size_t i = 0; i < kps.size(); ++i) {
    const auto& kp = kps[i];
    const float scale = OrbLevelScale(orb->options(), kp.octave);
    EXPECT_FLOAT_EQ(kp.size, 31 * scale);
    EXPECT_FLOAT_EQ(std::fmod(kp.angle, 360.f / kOrbAngleBins), 0.f);
    EXPECT_GE(kp.angle, 0.f);
    EXPECT_LT(kp.angle, 360.f);
    EXPECT_EQ(kp.pt.x, golden.keypoints[i].x * scale);
    EXPECT_EQ(cvRound(kp.pt.x / scale), golden.keypoints[i].x);
  }
  // Colour input goes through BGR2GRAY, exactly like a grey input.
  cv::Mat colour;
  cv::cvtColor(gray, colour, cv::COLOR_GRAY2BGR);
  std::vector<cv::KeyPoint> kps_colour;
  cv::Mat desc_colour;
  orb->detectAndCompute(colour, cv::noArray(), kps_colour, desc_colour);
  EXPECT_EQ(kps_colour.size(), kps.size());
  EXPECT_EQ(cv::norm(desc_colour, desc, cv::NORM_HAMMING), 0);
}

TEST(OrbTest, ComputeOnOwnKeypointsReproducesDetectAndCompute) {
  const auto path = FindDataFile("oxford-graf/graf3.png");
  if (!path) GTEST_SKIP() << "real data not found under " << DataDir();
  const cv::Mat gray = test::LoadGrayOrEmpty(*path);
  auto orb = Orb::create(800);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  orb->detectAndCompute(gray, cv::noArray(), kps, desc);
  std::vector<cv::KeyPoint> again = kps;
  cv::Mat desc2;
  orb->compute(gray, again, desc2);
  ASSERT_EQ(again.size(), kps.size());
  EXPECT_EQ(cv::norm(desc, desc2, cv::NORM_HAMMING), 0);
  // FAST keypoints (angle -1, octave 0) get an angle measured from the image; border keypoints are removed.
  std::vector<cv::KeyPoint> fast;
  cv::FAST(gray, fast, 20, true);
  const size_t before = fast.size();
  cv::Mat desc3;
  orb->compute(gray, fast, desc3);
  EXPECT_LT(fast.size(), before);
  EXPECT_EQ(desc3.rows, static_cast<int>(fast.size()));
  for (const auto& kp : fast) EXPECT_GE(kp.angle, 0.f);
}

TEST(OrbTest, MaskLimitsDetection) {
  const auto path = FindDataFile("oxford-graf/graf1.png");
  if (!path) GTEST_SKIP() << "real data not found under " << DataDir();
  const cv::Mat gray = test::LoadGrayOrEmpty(*path);
  cv::Mat mask(gray.size(), CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(0, 0, gray.cols / 2, gray.rows)).setTo(255);
  std::vector<cv::KeyPoint> kps;
  Orb::create(500)->detect(gray, kps, mask);
  ASSERT_FALSE(kps.empty());
  for (const auto& kp : kps) EXPECT_LT(kp.pt.x, gray.cols / 2 + 2);
}

TEST(OrbTest, ClearErrors) {
  EXPECT_THROW(Orb::create(500, 1.3f), InputError);
  EXPECT_THROW(Orb::create(500, 1.2f, 9), InputError);
  EXPECT_THROW(Orb::create(500, 1.2f, 8, 31, 0, 2, cv::ORB::FAST_SCORE), InputError);
  EXPECT_THROW(Orb::create(500, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20, "gpu"), InputError);
  OrbOptions no_timeout;
  no_timeout.accel.timeout = std::chrono::microseconds(0);
  EXPECT_THROW(Orb::create(no_timeout), InputError);
  auto orb = Orb::create(500, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20, "sw");
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  EXPECT_THROW(orb->detectAndCompute(cv::Mat(), cv::noArray(), kps, desc), InputError);
  EXPECT_THROW(orb->detectAndCompute(cv::Mat(50, 50, CV_16UC1, cv::Scalar(0)), cv::noArray(), kps, desc), InputError);
  EXPECT_THROW(orb->detectAndCompute(cv::Mat(50, 50, CV_8UC2, cv::Scalar(0)), cv::noArray(), kps, desc), InputError);
  kps = {cv::KeyPoint(10, 10, 31, 0, 0, 9)};
  EXPECT_THROW(orb->compute(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)), kps, desc), InputError);
}

}  // namespace
}  // namespace covis
