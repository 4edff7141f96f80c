#include "sw/orb/linear_exact_resize.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"
#include "sw/orb/orb_options.h"
#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

int CountDifferences(const cv::Mat& a, const cv::Mat& b) { return cv::countNonZero(a != b); }

// The chained ORB pyramid of every real image, level by level, against OpenCV's bit-exact resize.
TEST(LinearExactResizeTest, EqualsOpenCvOnOrbPyramidOfAllRealImages) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  for (const auto& image : images) {
    cv::Mat prev = test::LoadGrayOrEmpty(image.path);
    ASSERT_FALSE(prev.empty()) << image.path;
    const auto sizes = OrbLevelSizes(prev.size(), OrbOptions{});
    for (size_t k = 1; k < sizes.size(); ++k) {
      cv::Mat expected;
      cv::resize(prev, expected, sizes[k], 0, 0, cv::INTER_LINEAR_EXACT);
      const cv::Mat ours = ResizeLinearExact(prev, sizes[k]);
      ASSERT_EQ(ours.size(), expected.size());
      ASSERT_EQ(CountDifferences(ours, expected), 0) << image.name << " level " << k;
      prev = expected;
    }
  }
}

TEST(LinearExactResizeTest, EqualsOpenCvOnSyntheticSizes) {
  cv::RNG rng(99);
  const std::vector<std::pair<cv::Size, cv::Size>> cases = {
      {{101, 77}, {84, 64}}, {{64, 64}, {53, 53}}, {{7, 5}, {6, 4}},  {{33, 1}, {27, 1}},
      {{1, 40}, {1, 33}},    {{50, 50}, {50, 50}}, {{10, 10}, {3, 7}}, {{999, 13}, {832, 11}}};
  for (const auto& [src_size, dst_size] : cases) {
    cv::Mat src(src_size, CV_8UC1);
    rng.fill(src, cv::RNG::UNIFORM, 0, 256);
    cv::Mat expected;
    cv::resize(src, expected, dst_size, 0, 0, cv::INTER_LINEAR_EXACT);
    EXPECT_EQ(CountDifferences(ResizeLinearExact(src, dst_size), expected), 0) << src_size << " -> " << dst_size;
  }
}

TEST(LinearExactResizeTest, AxisWeightsAreQ8AndClampAtEdges) {
  const LinearExactAxis axis = MakeLinearExactAxis(640, 533);
  for (size_t d = 0; d < axis.weight1.size(); ++d) {
    EXPECT_LE(axis.weight1[d], 256);
    EXPECT_GE(axis.index0[d], 0);
    EXPECT_LT(axis.index1[d], 640);
    EXPECT_LE(axis.index1[d] - axis.index0[d], 1);
  }
  EXPECT_THROW(MakeLinearExactAxis(0, 3), InputError);
}

TEST(LinearExactResizeTest, RejectsBadInput) {
  EXPECT_THROW(ResizeLinearExact(cv::Mat(), {3, 3}), InputError);
  EXPECT_THROW(ResizeLinearExact(cv::Mat(4, 4, CV_16UC1, cv::Scalar(0)), {3, 3}), InputError);
  EXPECT_THROW(ResizeLinearExact(cv::Mat(4, 4, CV_8UC1, cv::Scalar(0)), {0, 3}), InputError);
}

}  // namespace
}  // namespace covis
