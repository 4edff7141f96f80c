// The ORB driver and the frame schedule with hls/orb's C-simulation as the two IPs (the fake platform's kernels are
// sim::RunOrbLevelCsim / sim::RunOrbPatchCsim on its memory): the driver + HLS kernels equal the golden model bit
// for bit on real images, at 500 and 1000 features.
#include <gtest/gtest.h>

#include "drivers/orb/orb_driver.h"
#include "sw/core/data_dir.h"
#include "sw/orb/orb_accel_engine.h"
#include "tests/support/test_data.h"
#include "tests/unit/orb_driver/hls_orb_kernels.h"
#include "tests/unit/orb_driver/orb_features_equal.h"

namespace covis::drivers {
namespace {

TEST(OrbDriverOnHlsKernels, RealImagesAreBitIdenticalToTheGoldenModel) {
  std::vector<test::NamedImage> images;
  for (const char* f : {"oxford-graf/graf3.png", "opencv-box/box.png", "rgbd-pair/2.png"}) {
    if (auto p = FindDataFile(f)) images.push_back({f, *p});
  }
  for (const auto& k : test::KittiFrames(2)) images.push_back(k);
  COVIS_REQUIRE_DATA(images);
  test::FakeOrbPlatform platform(test::HlsOrbKernels());
  OrbDriver driver(platform, OrbDriverOptions{});
  for (const auto& named : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(named.path);
    ASSERT_FALSE(gray.empty()) << named.path;
    for (int n : {500, 1000}) {
      OrbOptions o;
      o.nfeatures = n;
      o.accel.backend = accel::Backend::kOff;
      const OrbFeatures expected = ExtractOrbGolden(gray, cv::Mat(), o);
      EXPECT_TRUE(test::OrbFeaturesEqual(RunOrbFrame(driver, gray, cv::Mat(), o), expected))
          << named.name << " n=" << n;
      EXPECT_EQ(platform.runs("orb_patch_accel") % 2, 0);  // Harris then describe, per level with keypoints
    }
  }
}

TEST(OrbDriverOnHlsKernels, MaskedFramesMatch) {
  const auto p = FindDataFile("oxford-graf/graf1.png");
  if (!p) GTEST_SKIP() << "real data not found under " << DataDir();
  const cv::Mat gray = test::LoadGrayOrEmpty(*p);
  cv::Mat mask(gray.size(), CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(100, 80, 400, 300)).setTo(255);
  test::FakeOrbPlatform platform(test::HlsOrbKernels());
  OrbDriver driver(platform, OrbDriverOptions{});
  OrbOptions o;
  o.nfeatures = 800;
  o.accel.backend = accel::Backend::kOff;
  EXPECT_TRUE(test::OrbFeaturesEqual(RunOrbFrame(driver, gray, mask, o), ExtractOrbGolden(gray, mask, o)));
}

}  // namespace
}  // namespace covis::drivers
