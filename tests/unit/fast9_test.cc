#include "sw/fast/fast9.h"

#include <algorithm>
#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

using CornerSet = std::set<std::tuple<int, int, int>>;

CornerSet OpenCvCorners(const cv::Mat& image, int threshold) {
  std::vector<cv::KeyPoint> kps;
  cv::FAST(image, kps, threshold, true, cv::FastFeatureDetector::TYPE_9_16);
  CornerSet set;
  for (const auto& kp : kps) {
    set.insert({static_cast<int>(kp.pt.x), static_cast<int>(kp.pt.y), static_cast<int>(kp.response)});
  }
  return set;
}

CornerSet ToSet(const std::vector<FastCorner>& corners) {
  CornerSet set;
  for (const auto& c : corners) set.insert({c.x, c.y, c.score});
  return set;
}

bool IsRasterOrder(const std::vector<FastCorner>& corners) {
  return std::is_sorted(corners.begin(), corners.end(), [](const FastCorner& a, const FastCorner& b) {
    return std::tie(a.y, a.x) < std::tie(b.y, b.x);
  });
}

void ExpectEqualsOpenCv(const cv::Mat& image, int threshold, const std::string& what) {
  const auto ours = DetectFast9(image, {threshold});
  EXPECT_TRUE(IsRasterOrder(ours)) << what;
  EXPECT_EQ(ours.size(), ToSet(ours).size()) << what << ": duplicate corners";
  EXPECT_EQ(ToSet(ours), OpenCvCorners(image, threshold)) << what << " t=" << threshold;
}

TEST(Fast9Test, EqualsOpenCvOnAllRealImages) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    ASSERT_FALSE(gray.empty()) << image.path;
    for (int t : {7, 20, 40}) ExpectEqualsOpenCv(gray, t, image.name);
  }
}

TEST(Fast9Test, ReferenceAgreesWithFastPath) {
  cv::Mat noise(97, 131, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  for (int t : {0, 5, 20, 80, 255}) {
    EXPECT_EQ(DetectFast9(noise, {t}), DetectFast9Reference(noise, {t})) << "t=" << t;
  }
}

TEST(Fast9Test, EdgeCases) {
  cv::RNG rng(12345);
  cv::Mat flat(64, 64, CV_8UC1, cv::Scalar(128));
  EXPECT_TRUE(DetectFast9(flat, {0}).empty());
  ExpectEqualsOpenCv(flat, 0, "flat");

  cv::Mat checker(64, 80, CV_8UC1);
  for (int y = 0; y < checker.rows; ++y)
    for (int x = 0; x < checker.cols; ++x) checker.at<uint8_t>(y, x) = ((x / 4 + y / 4) % 2) ? 230 : 20;
  for (int t : {0, 7, 20, 40, 255}) ExpectEqualsOpenCv(checker, t, "checkerboard");

  cv::Mat noise(120, 160, CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  for (int t : {0, 7, 20, 40, 128, 254, 255}) ExpectEqualsOpenCv(noise, t, "noise");

  for (int size : {7, 8, 9, 13}) {
    cv::Mat small(size, size, CV_8UC1);
    rng.fill(small, cv::RNG::UNIFORM, 0, 256);
    for (int t : {0, 7, 20}) ExpectEqualsOpenCv(small, t, "small " + std::to_string(size));
  }
  for (int width = 1; width <= 6; ++width) {
    cv::Mat narrow(50, width, CV_8UC1);
    rng.fill(narrow, cv::RNG::UNIFORM, 0, 256);
    EXPECT_TRUE(DetectFast9(narrow, {0}).empty()) << "width " << width;
    ExpectEqualsOpenCv(narrow, 0, "width " + std::to_string(width));
  }
  for (auto [w, h] : {std::pair{33, 17}, {101, 7}, {7, 99}, {255, 129}}) {
    cv::Mat odd(h, w, CV_8UC1);
    rng.fill(odd, cv::RNG::UNIFORM, 0, 256);
    for (int t : {0, 20}) ExpectEqualsOpenCv(odd, t, "odd " + std::to_string(w) + "x" + std::to_string(h));
  }
}

TEST(Fast9Test, RejectsBadInput) {
  EXPECT_THROW(DetectFast9(cv::Mat(), {20}), InputError);
  EXPECT_THROW(DetectFast9(cv::Mat(10, 10, CV_16UC1, cv::Scalar(0)), {20}), InputError);
  EXPECT_THROW(DetectFast9(cv::Mat(10, 10, CV_8UC3, cv::Scalar(0)), {20}), InputError);
  EXPECT_THROW(DetectFast9(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), {-1}), InputError);
  EXPECT_THROW(DetectFast9(cv::Mat(10, 10, CV_8UC1, cv::Scalar(0)), {256}), InputError);
}

}  // namespace
}  // namespace covis
