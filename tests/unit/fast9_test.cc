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

// The fast path equals the plain definition element by element (same order), and both equal cv::FAST.
void ExpectEqualsOpenCvAndReference(const cv::Mat& image, int threshold, const std::string& what) {
  ExpectEqualsOpenCv(image, threshold, what);
  EXPECT_EQ(DetectFast9(image, {threshold}), DetectFast9Reference(image, {threshold})) << what << " t=" << threshold;
  EXPECT_EQ(ToSet(DetectFast9Reference(image, {threshold})), OpenCvCorners(image, threshold))
      << what << " t=" << threshold << " (reference)";
}

bool IsKitti(const test::NamedImage& image) { return image.name.rfind("kitti07/", 0) == 0; }

// DetectFast9 (the SIMD path) against cv::FAST on all 170 real images at t = 7, 20, 40.
TEST(Fast9Test, EqualsOpenCvOnAllRealImages) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    ASSERT_FALSE(gray.empty()) << image.path;
    for (int t : {7, 20, 40}) ExpectEqualsOpenCv(gray, t, image.name);
  }
}

// The plain definition is ~100x slower, so the default run holds it to the fast path on every non-KITTI image
// and 4 KITTI frames; fast9_reference_test (label slow) does all 170 images. Both use t = 7, 20, 40.
TEST(Fast9Test, ReferenceEqualsFastPathOnRealImages) {
  auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  std::erase_if(images, IsKitti);
  for (const auto& frame : test::KittiFrames(4)) images.push_back(frame);
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    ASSERT_FALSE(gray.empty()) << image.path;
    for (int t : {7, 20, 40}) EXPECT_EQ(DetectFast9(gray, {t}), DetectFast9Reference(gray, {t})) << image.name << " t=" << t;
  }
}

TEST(Fast9Test, EdgeCases) {
  cv::RNG rng(12345);
  cv::Mat flat(64, 64, CV_8UC1, cv::Scalar(128));
  EXPECT_TRUE(DetectFast9(flat, {0}).empty());
  ExpectEqualsOpenCvAndReference(flat, 0, "flat");

  cv::Mat checker(64, 80, CV_8UC1);
  for (int y = 0; y < checker.rows; ++y)
    for (int x = 0; x < checker.cols; ++x) checker.at<uint8_t>(y, x) = ((x / 4 + y / 4) % 2) ? 230 : 20;
  for (int t : {0, 7, 20, 40, 255}) ExpectEqualsOpenCvAndReference(checker, t, "checkerboard");

  cv::Mat noise(120, 160, CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  for (int t : {0, 7, 20, 40, 128, 254, 255}) ExpectEqualsOpenCvAndReference(noise, t, "noise");

  for (int size : {7, 8, 9, 13}) {
    cv::Mat small(size, size, CV_8UC1);
    rng.fill(small, cv::RNG::UNIFORM, 0, 256);
    for (int t : {0, 7, 20}) ExpectEqualsOpenCvAndReference(small, t, "small " + std::to_string(size));
  }
  for (int width = 1; width <= 6; ++width) {
    cv::Mat narrow(50, width, CV_8UC1);
    rng.fill(narrow, cv::RNG::UNIFORM, 0, 256);
    EXPECT_TRUE(DetectFast9(narrow, {0}).empty()) << "width " << width;
    ExpectEqualsOpenCvAndReference(narrow, 0, "width " + std::to_string(width));
  }
  for (auto [w, h] : {std::pair{33, 17}, {101, 7}, {7, 99}, {255, 129}}) {
    cv::Mat odd(h, w, CV_8UC1);
    rng.fill(odd, cv::RNG::UNIFORM, 0, 256);
    for (int t : {0, 20}) ExpectEqualsOpenCvAndReference(odd, t, "odd " + std::to_string(w) + "x" + std::to_string(h));
  }
}

// Images whose pixels sit at 0 and 255 stress the saturating arithmetic of the SIMD path; heights 7..9 and
// widths around one and two SIMD blocks (16 and 32 lanes + the 6 border columns) stress the line tails.
TEST(Fast9Test, SaturationAndBlockTails) {
  cv::RNG rng(2024);
  cv::Mat binary(60, 70, CV_8UC1);
  rng.fill(binary, cv::RNG::UNIFORM, 0, 2);
  binary *= 255;
  for (int t : {0, 1, 127, 253, 254, 255}) ExpectEqualsOpenCvAndReference(binary, t, "binary 0/255");
  for (int w : {21, 22, 23, 24, 37, 38, 39, 40, 41, 53, 69, 70, 71}) {
    for (int h : {7, 9, 23}) {
      cv::Mat img(h, w, CV_8UC1);
      rng.fill(img, cv::RNG::UNIFORM, 0, 256);
      for (int t : {0, 15}) ExpectEqualsOpenCvAndReference(img, t, std::to_string(w) + "x" + std::to_string(h));
    }
  }
}

// A view into a larger image (step != cols): offsets must come from the step.
TEST(Fast9Test, RoiInput) {
  cv::Mat big(200, 300, CV_8UC1);
  cv::RNG rng(77);
  rng.fill(big, cv::RNG::UNIFORM, 0, 256);
  cv::Mat roi = big(cv::Rect(17, 9, 151, 90));
  ASSERT_FALSE(roi.isContinuous());
  for (int t : {5, 30}) {
    EXPECT_EQ(DetectFast9(roi, {t}), DetectFast9Reference(roi, {t}));
    EXPECT_EQ(DetectFast9(roi, {t}), DetectFast9(roi.clone(), {t}));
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
