#include "sw/orb/orb_pyramid.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"
#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

TEST(OrbPyramidTest, ChainsExactResizeOnRealImages) {
  auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  images.resize(std::min<size_t>(images.size(), 10));
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    const auto pyramid = BuildOrbPyramid(gray, OrbOptions{});
    ASSERT_EQ(pyramid.size(), 8u);
    EXPECT_EQ(pyramid[0].data, gray.data) << "level 0 is the image itself";
    for (size_t k = 1; k < pyramid.size(); ++k) {
      cv::Mat expected;
      cv::resize(pyramid[k - 1], expected, OrbLevelSizes(gray.size(), OrbOptions{})[k], 0, 0, cv::INTER_LINEAR_EXACT);
      EXPECT_EQ(cv::countNonZero(pyramid[k] != expected), 0) << image.name << " level " << k;
    }
  }
}

TEST(OrbPyramidTest, MaskPyramidKeepsOnlyFullMaskPixels) {
  cv::Mat mask(480, 640, CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(100, 100, 301, 200)).setTo(255);
  const auto masks = BuildOrbMaskPyramid(mask, OrbOptions{});
  ASSERT_EQ(masks.size(), 8u);
  for (size_t k = 1; k < masks.size(); ++k) {
    double lo = 0, hi = 0;
    cv::minMaxLoc(masks[k], &lo, &hi);
    EXPECT_EQ(lo, 0);
    EXPECT_EQ(hi, 255);
    EXPECT_EQ(cv::countNonZero(masks[k] != 0), cv::countNonZero(masks[k] == 255)) << "level " << k;
    EXPECT_LT(cv::countNonZero(masks[k]), masks[k].total());
  }
  EXPECT_TRUE(BuildOrbMaskPyramid(cv::Mat(), OrbOptions{}).empty());
}

TEST(OrbPyramidTest, RejectsBadInput) {
  EXPECT_THROW(BuildOrbPyramid(cv::Mat(), OrbOptions{}), InputError);
  EXPECT_THROW(BuildOrbPyramid(cv::Mat(10, 10, CV_8UC3, cv::Scalar(0)), OrbOptions{}), InputError);
  EXPECT_THROW(BuildOrbPyramid(cv::Mat(1, 1, CV_8UC1, cv::Scalar(0)), OrbOptions{}), InputError);
}

}  // namespace
}  // namespace covis
