#include "sw/orb/gaussian_blur7.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

cv::Mat OpenCvBlur(const cv::Mat& image) {
  cv::Mat whole = image.clone();  // a whole Mat, not an ROI: OpenCV's fixed-point path
  cv::Mat out;
  cv::GaussianBlur(whole, out, cv::Size(7, 7), 2, 2, cv::BORDER_REFLECT_101);
  return out;
}

TEST(GaussianBlur7Test, EqualsOpenCvOnEveryPyramidLevelOfAllRealImages) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    ASSERT_FALSE(gray.empty()) << image.path;
    const auto pyramid = BuildOrbPyramid(gray, OrbOptions{});
    for (size_t k = 0; k < pyramid.size(); ++k) {
      ASSERT_EQ(cv::countNonZero(GaussianBlur7(pyramid[k]) != OpenCvBlur(pyramid[k])), 0)
          << image.name << " level " << k;
    }
  }
}

TEST(GaussianBlur7Test, EqualsOpenCvOnSmallAndExtremeImages) {
  cv::RNG rng(5);
  for (const cv::Size size : {cv::Size(4, 4), cv::Size(5, 9), cv::Size(13, 4), cv::Size(64, 31), cv::Size(200, 150)}) {
    cv::Mat noise(size, CV_8UC1);
    rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
    EXPECT_EQ(cv::countNonZero(GaussianBlur7(noise) != OpenCvBlur(noise)), 0) << size;
    cv::Mat binary = noise > 127;
    EXPECT_EQ(cv::countNonZero(GaussianBlur7(binary) != OpenCvBlur(binary)), 0) << size;
  }
  const cv::Mat white(20, 20, CV_8UC1, cv::Scalar(255));
  EXPECT_EQ(cv::countNonZero(GaussianBlur7(white) != 255), 0) << "the kernel sums to 256: no overflow, no loss";
}

TEST(GaussianBlur7Test, RejectsBadInput) {
  EXPECT_THROW(GaussianBlur7(cv::Mat()), InputError);
  EXPECT_THROW(GaussianBlur7(cv::Mat(3, 10, CV_8UC1, cv::Scalar(0))), InputError);
  EXPECT_THROW(GaussianBlur7(cv::Mat(10, 10, CV_32FC1, cv::Scalar(0))), InputError);
}

}  // namespace
}  // namespace covis
