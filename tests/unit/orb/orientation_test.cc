#include "sw/orb/orientation.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

// Nearest bin centre of the exact angle, computed in long double (64-bit mantissa).
int ReferenceBin(long double m10, long double m01) {
  if (m10 == 0 && m01 == 0) return 0;
  long double deg = std::atan2(m01, m10) * 180.0L / 3.14159265358979323846264338327950288L;
  if (deg < 0) deg += 360;
  const long double step = 360.0L / kOrbAngleBins;
  return static_cast<int>(std::floor(deg / step + 0.5L)) % kOrbAngleBins;
}

// Every integer vector next to every bin boundary in the first octant, for |m10| up to the moment bound: the
// integer quantiser must agree with atan2 on both sides of each boundary.
TEST(OrientationTest, QuantiserEqualsAtan2AtEveryBoundaryExhaustively) {
  const long double pi = 3.14159265358979323846264338327950288L;
  int64_t checked = 0;
  const long double step = 360.0L / kOrbAngleBins;
  for (int i = 0; i < kOrbAngleBins / 8; ++i) {
    const long double t = std::tan((step / 2 + step * i) * pi / 180.0L);
    for (int32_t ax = 1; ax <= kOrbMomentBound; ++ax) {
      const int32_t below = static_cast<int32_t>(std::floor(ax * t));
      for (int32_t ay : {below, below + 1}) {
        ASSERT_EQ(QuantizeOrbAngle(ax, ay), ReferenceBin(ax, ay)) << "m10=" << ax << " m01=" << ay;
        ASSERT_EQ(QuantizeOrbAngle(ay, ax), ReferenceBin(ay, ax)) << "m10=" << ay << " m01=" << ax;
        checked += 2;
      }
    }
  }
  EXPECT_EQ(checked, 4LL * kOrbMomentBound * kOrbAngleBins / 8);
}

TEST(OrientationTest, QuantiserUnfoldsAllQuadrants) {
  cv::RNG rng(11);
  for (int i = 0; i < 200000; ++i) {
    const int32_t m10 = rng.uniform(-kOrbMomentBound, kOrbMomentBound + 1);
    const int32_t m01 = rng.uniform(-kOrbMomentBound, kOrbMomentBound + 1);
    ASSERT_EQ(QuantizeOrbAngle(m10, m01), ReferenceBin(m10, m01)) << m10 << "," << m01;
  }
  // Axes and diagonals.
  constexpr int q = kOrbAngleBins / 4;
  EXPECT_EQ(QuantizeOrbAngle(0, 0), 0);
  EXPECT_EQ(QuantizeOrbAngle(5, 0), 0);
  EXPECT_EQ(QuantizeOrbAngle(0, 5), q);
  EXPECT_EQ(QuantizeOrbAngle(-5, 0), 2 * q);
  EXPECT_EQ(QuantizeOrbAngle(0, -5), 3 * q);
  EXPECT_EQ(QuantizeOrbAngle(7, 7), q / 2);
  EXPECT_EQ(QuantizeOrbAngle(-7, 7), q + q / 2);
  EXPECT_EQ(QuantizeOrbAngle(-7, -7), 2 * q + q / 2);
  EXPECT_EQ(QuantizeOrbAngle(7, -7), 3 * q + q / 2);
  EXPECT_EQ(QuantizeOrbAngle(kOrbMomentBound, -1), 0);
}

TEST(OrientationTest, MomentsEqualDirectDiscSum) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  const cv::Mat gray = test::LoadGrayOrEmpty(images[0].path);
  cv::RNG rng(2);
  for (int n = 0; n < 200; ++n) {
    const int x = rng.uniform(15, gray.cols - 15), y = rng.uniform(15, gray.rows - 15);
    int64_t m10 = 0, m01 = 0;
    for (int v = -15; v <= 15; ++v)
      for (int u = -kOrbUmax[std::abs(v)]; u <= kOrbUmax[std::abs(v)]; ++u) {
        m10 += u * gray.at<uint8_t>(y + v, x + u);
        m01 += v * gray.at<uint8_t>(y + v, x + u);
      }
    const OrbMoments m = IntensityMoments(gray, x, y);
    ASSERT_EQ(m.m10, m10);
    ASSERT_EQ(m.m01, m01);
    // Against cv::ORB's float angle: within half a bin plus fastAtan2's ~0.3 degree error.
    const float cv_angle = cv::fastAtan2(static_cast<float>(m01), static_cast<float>(m10));
    float diff = std::fabs(OrbAngleBinDegrees(QuantizeOrbAngle(m.m10, m.m01)) - cv_angle);
    diff = std::min(diff, 360.f - diff);
    EXPECT_LE(diff, 180.f / kOrbAngleBins + 0.35f);
  }
  // The bound the quantiser's 64-bit products rely on.
  cv::Mat white(40, 40, CV_8UC1, cv::Scalar(0));
  white(cv::Rect(20, 0, 20, 40)).setTo(255);
  EXPECT_EQ(IntensityMoments(white, 19, 20).m10, kOrbMomentBound);
}

TEST(OrientationTest, DegreesToBin) {
  const float step = 360.f / kOrbAngleBins;
  EXPECT_EQ(OrbAngleBinFromDegrees(0.f), 0);
  EXPECT_EQ(OrbAngleBinFromDegrees(0.49f * step), 0);
  EXPECT_EQ(OrbAngleBinFromDegrees(0.51f * step), 1);
  EXPECT_EQ(OrbAngleBinFromDegrees(360.f - 0.3f * step), 0);
  EXPECT_EQ(OrbAngleBinFromDegrees(90.f), kOrbAngleBins / 4);
  EXPECT_EQ(OrbAngleBinFromDegrees(-90.f), 3 * kOrbAngleBins / 4);
  EXPECT_EQ(OrbAngleBinFromDegrees(720.f + step), 1);
  for (int b = 0; b < kOrbAngleBins; ++b) EXPECT_EQ(OrbAngleBinFromDegrees(OrbAngleBinDegrees(b)), b);
}

}  // namespace
}  // namespace covis
