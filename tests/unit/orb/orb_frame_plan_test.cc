#include "sw/orb/orb_frame_plan.h"

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "sw/orb/linear_exact_resize.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/orb_accel_engine.h"
#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

TEST(OrbFramePlanTest, SizesBudgetsAndActiveLevels) {
  OrbOptions options;
  options.nfeatures = 1000;
  const OrbFramePlan plan = MakeOrbFramePlan({640, 480}, options);
  ASSERT_EQ(plan.levels.size(), 8u);
  const int widths[] = {640, 533, 444, 370, 309, 257, 214, 179};
  const int budgets[] = {217, 181, 151, 126, 105, 87, 73, 60};
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(plan.levels[k].size.width, widths[k]);
    EXPECT_EQ(plan.levels[k].budget, budgets[k]);
    EXPECT_TRUE(plan.levels[k].detects);
    EXPECT_EQ(plan.levels[k].scale, OrbLevelScale(options, k));
  }
  EXPECT_EQ(plan.levels[7].size, cv::Size(179, 134));
  EXPECT_EQ(plan.levels[7].next_size, cv::Size(0, 0));
  EXPECT_TRUE(plan.levels[7].resize_taps.empty());
  EXPECT_EQ(plan.levels[0].resize_taps.size(), 533u + 400u);
  EXPECT_EQ(plan.total_budget, 1000);
  EXPECT_EQ(plan.active_levels, 8);

  // 200x150: level 3 is 116x87 and detects (> 62), level 4 is 96x72 and detects too; level 6 is 67x50: no.
  const OrbFramePlan small = MakeOrbFramePlan({200, 150}, options);
  int active = 0;
  while (active < 8 && small.levels[active].detects) ++active;
  EXPECT_EQ(small.active_levels, active);
  EXPECT_LT(small.active_levels, 8);
  for (int k = small.active_levels; k < 8; ++k) EXPECT_FALSE(small.levels[k].detects);
}

TEST(OrbFramePlanTest, ResizeTapsReproduceThePyramidOnRealImages) {
  std::vector<test::NamedImage> images;
  for (const auto& image : test::AllRealImages()) {
    if (image.name == "graf1" || image.name == "box" || image.name == "kitti07/000000" || image.name == "rgbd/2") {
      images.push_back(image);
    }
  }
  COVIS_REQUIRE_DATA(images);
  OrbOptions options;
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    const OrbFramePlan plan = MakeOrbFramePlan(gray.size(), options);
    const auto pyramid = BuildOrbPyramid(gray, options);
    for (int k = 0; k + 1 < options.nlevels; ++k) {
      const OrbLevelPlan& level = plan.levels[k];
      ASSERT_EQ(level.next_size, pyramid[k + 1].size());
      const std::vector<uint32_t> words = orb_frame::CoefWords(level.resize_taps);
      for (size_t i = 0; i < level.resize_taps.size(); ++i) {
        const bool column = i < static_cast<size_t>(level.next_size.width);
        const uint32_t src = column ? level.size.width : level.size.height;
        const uint32_t w1 = level.resize_taps[i].weight1;
        EXPECT_LE(w1, 256u);
        EXPECT_LT(level.resize_taps[i].index0 + (w1 != 0 ? 1 : 0), src);
        // The word orb_level reads holds the tap exactly.
        EXPECT_EQ(words[i] >> 25, 0u);
        EXPECT_EQ(drivers::OrbResizeCoefIndex0(words[i]), level.resize_taps[i].index0);
        EXPECT_EQ(drivers::OrbResizeCoefWeight1(words[i]), w1);
      }
      const cv::Mat next = ResizeWithOrbTaps(pyramid[k], level.next_size, level.resize_taps);
      ASSERT_EQ(cv::countNonZero(next != pyramid[k + 1]), 0) << image.name << " level " << k + 1;
    }
  }
}

TEST(OrbFramePlanTest, BadInputIsRejected) {
  OrbOptions options;
  EXPECT_THROW(MakeOrbFramePlan({4096, 100}, options), InputError);
  EXPECT_THROW(MakeOrbFramePlan({0, 100}, options), InputError);
  EXPECT_THROW(MakeOrbFramePlan({1, 1}, options), InputError);  // level 7 would be 0x0 (1 / 1.2^7 = 0.28)
  EXPECT_NO_THROW(MakeOrbFramePlan({3, 3}, options));  // 3 / 1.2^7 = 0.84 rounds to 1: tiny, but no keypoints
  options.nlevels = 9;
  EXPECT_THROW(MakeOrbFramePlan({640, 480}, options), InputError);
  cv::Mat src(10, 10, CV_8UC1, cv::Scalar(0));
  EXPECT_THROW(ResizeWithOrbTaps(src, {5, 5}, std::vector<OrbResizeTap>(9)), InputError);
  std::vector<OrbResizeTap> taps(10, OrbResizeTap{9, 128});  // index1 = 10 is outside
  EXPECT_THROW(ResizeWithOrbTaps(src, {5, 5}, taps), InputError);
}

}  // namespace
}  // namespace covis
