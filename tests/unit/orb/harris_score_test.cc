#include "sw/orb/harris_score.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

// Independent reference: the ORB gradients are exactly OpenCV's 3x3 Sobel, summed over the 7x7 window.
HarrisSums SobelSums(const cv::Mat& image, int x, int y) {
  cv::Mat gx, gy;
  cv::Sobel(image, gx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(image, gy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  HarrisSums s;
  for (int dy = -3; dy <= 3; ++dy)
    for (int dx = -3; dx <= 3; ++dx) {
      const int64_t ix = gx.at<int16_t>(y + dy, x + dx), iy = gy.at<int16_t>(y + dy, x + dx);
      s.a += ix * ix;
      s.b += iy * iy;
      s.c += ix * iy;
    }
  return s;
}

// cv::ORB's float formula, as it computes it.
float CvOrbResponse(const HarrisSums& s) {
  const float scale = 1.0f / ((1 << 2) * 7 * 255.0f);
  const float s4 = scale * scale * scale * scale;
  const float a = static_cast<float>(s.a), b = static_cast<float>(s.b), c = static_cast<float>(s.c);
  return (a * b - c * c - 0.04f * (a + b) * (a + b)) * s4;
}

TEST(HarrisScoreTest, SumsEqualSobelReferenceOnRealImage) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  const cv::Mat gray = test::LoadGrayOrEmpty(images[0].path);
  cv::RNG rng(3);
  for (int i = 0; i < 300; ++i) {
    const int x = rng.uniform(4, gray.cols - 4), y = rng.uniform(4, gray.rows - 4);
    const HarrisSums ours = HarrisWindowSums(gray, x, y), ref = SobelSums(gray, x, y);
    ASSERT_EQ(ours.a, ref.a);
    ASSERT_EQ(ours.b, ref.b);
    ASSERT_EQ(ours.c, ref.c);
    EXPECT_EQ(HarrisScore(gray, x, y), 25 * (ref.a * ref.b - ref.c * ref.c) - (ref.a + ref.b) * (ref.a + ref.b));
    const float want = CvOrbResponse(ref);
    EXPECT_NEAR(HarrisScoreToResponse(HarrisScore(gray, x, y)), want, 1e-4f * std::abs(want) + 1e-12f);
  }
}

TEST(HarrisScoreTest, ExtremeWindowDoesNotOverflow) {
  // A checkerboard of 0/255 maximises |Ix| and |Iy| (1020): the 64-bit formula must still be exact.
  cv::Mat checker(16, 16, CV_8UC1);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) checker.at<uint8_t>(y, x) = ((x + y) & 1) ? 255 : 0;
  cv::Mat stripes(16, 16, CV_8UC1);
  for (int y = 0; y < 16; ++y)
    for (int x = 0; x < 16; ++x) stripes.at<uint8_t>(y, x) = (x & 1) ? 255 : 0;
  for (const cv::Mat& m : {checker, stripes}) {
    const HarrisSums s = SobelSums(m, 8, 8);
    EXPECT_EQ(HarrisScore(m, 8, 8), 25 * (s.a * s.b - s.c * s.c) - (s.a + s.b) * (s.a + s.b));
  }
  const cv::Mat flat(16, 16, CV_8UC1, cv::Scalar(77));
  EXPECT_EQ(HarrisScore(flat, 8, 8), 0);
}

}  // namespace
}  // namespace covis
