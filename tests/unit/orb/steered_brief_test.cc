#include "sw/orb/steered_brief.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sw/orb/gaussian_blur7.h"
#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

TEST(SteeredBriefTest, PatternIsTheLearnedOne) {
  // Spot values and range of the published pattern (a transcription error would show here or in the cv::ORB
  // comparison of orb_golden_test).
  EXPECT_EQ(kOrbLearnedPattern[0][0], 8);
  EXPECT_EQ(kOrbLearnedPattern[0][3], 5);
  EXPECT_EQ(kOrbLearnedPattern[255][0], -1);
  EXPECT_EQ(kOrbLearnedPattern[255][3], -11);
  for (int i = 0; i < 256; ++i)
    for (int k = 0; k < 4; ++k) {
      EXPECT_GE(kOrbLearnedPattern[i][k], -13);
      EXPECT_LE(kOrbLearnedPattern[i][k], 12);
    }
}

TEST(SteeredBriefTest, TableIsRotationOfPatternAndFarFromRoundingTies) {
  const auto& table = SteeredBriefTable();
  for (int i = 0; i < 256; ++i) {
    EXPECT_EQ(table[0][i].dx1, kOrbLearnedPattern[i][0]);
    EXPECT_EQ(table[0][i].dy2, kOrbLearnedPattern[i][3]);
    // A quarter turn maps (x, y) to (-y, x) exactly.
    EXPECT_EQ(table[kOrbAngleBins / 4][i].dx1, -kOrbLearnedPattern[i][1]);
    EXPECT_EQ(table[kOrbAngleBins / 4][i].dy1, kOrbLearnedPattern[i][0]);
  }
  double closest = 1;
  for (int bin = 0; bin < kOrbAngleBins; ++bin) {
    if (bin % (kOrbAngleBins / 4) == 0) continue;
    const long double t = bin * 2.0L * 3.14159265358979323846264338327950288L / kOrbAngleBins;
    for (int i = 0; i < 256; ++i)
      for (int p = 0; p < 2; ++p) {
        const long double x = kOrbLearnedPattern[i][2 * p], y = kOrbLearnedPattern[i][2 * p + 1];
        const long double rx = x * std::cos(t) - y * std::sin(t), ry = x * std::sin(t) + y * std::cos(t);
        for (long double r : {rx, ry}) {
          const long double frac = r - std::floor(r);
          closest = std::min(closest, static_cast<double>(std::fabs(frac - 0.5L)));
        }
        const SteeredTest& s = table[bin][i];
        EXPECT_EQ(p ? s.dx2 : s.dx1, std::lround(static_cast<double>(rx)));
        EXPECT_EQ(p ? s.dy2 : s.dy1, std::lround(static_cast<double>(ry)));
      }
  }
  EXPECT_GT(closest, 1e-6) << "a rotated sample sits on a rounding tie: the table would depend on libm";
  EXPECT_EQ(SteeredBriefReach(), 18);
}

TEST(SteeredBriefTest, DescriptorBitsAreTheTests) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  const cv::Mat blurred = GaussianBlur7(test::LoadGrayOrEmpty(images[0].path));
  const auto& table = SteeredBriefTable();
  cv::RNG rng(8);
  for (int n = 0; n < 100; ++n) {
    const int x = rng.uniform(18, blurred.cols - 18), y = rng.uniform(18, blurred.rows - 18);
    const int bin = rng.uniform(0, 32);
    uint8_t desc[32];
    ComputeSteeredBrief(blurred, x, y, bin, desc);
    for (int t = 0; t < 256; ++t) {
      const SteeredTest& s = table[bin][t];
      const bool bit = blurred.at<uint8_t>(y + s.dy1, x + s.dx1) < blurred.at<uint8_t>(y + s.dy2, x + s.dx2);
      ASSERT_EQ(((desc[t / 8] >> (t % 8)) & 1) != 0, bit) << "test " << t;
    }
  }
}

}  // namespace
}  // namespace covis
