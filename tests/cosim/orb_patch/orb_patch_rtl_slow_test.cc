// orb_patch_accel RTL, full run (label slow): the whole ARM-side per-level flow with the RTL as the patch engine ==
// ExtractOrbGolden on graf1-6, box, box_in_scene, the RGB-D pair and 20 KITTI frames, at 500 and 1000 features,
// two of three runs with random back-pressure on all AXI channels.
#include <iostream>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "tests/cosim/orb_patch/orb_patch_flow.h"
#include "tests/support/test_data.h"

namespace covis::test {
namespace {

TEST(OrbPatchRtlSlowTest, FrameFlowEqualsExtractOrbGoldenOnAllImages) {
  std::vector<NamedImage> images;
  for (const NamedImage& im : AllRealImages()) {
    if (im.name.rfind("kitti", 0) != 0) images.push_back(im);
  }
  for (const NamedImage& im : KittiFrames(20)) images.push_back(im);
  COVIS_REQUIRE_DATA(images);
  FlowCycles c;
  int index = 0;
  for (const NamedImage& im : images) {
    const cv::Mat gray = LoadGrayOrEmpty(im.path);
    ASSERT_FALSE(gray.empty()) << im.path;
    for (int n : {500, 1000}) {
      OrbOptions options;
      options.nfeatures = n;
      // Runs alternate: no stalls, DDR-side stalls (DdrOptions), harness-side gating of both sides.
      OrbPatchRtlOptions o = Options(index % 3 == 2 ? 0.25 : 0.0, 100 + index);
      if (index % 3 == 1) o.ddr.SetAllStalls(0.25, 100 + index);
      OrbPatchRtl rtl(o);
      const OrbFeatures got = ExtractWithRtl(rtl, gray, options, &c);
      ExpectSameFeatures(got, ExtractOrbGolden(gray, cv::Mat(), options), im.name + " n=" + std::to_string(n));
      ++index;
    }
  }
  std::cout << "[orb_patch cycles] " << images.size() << " images x {500, 1000}: Harris "
            << double(c.harris_cycles) / double(c.harris_keypoints) << " cycles/kp, describe "
            << double(c.describe_cycles) / double(c.describe_keypoints) << " cycles/kp (2 of 3 runs with random stalls 0.25)\n";
}

}  // namespace
}  // namespace covis::test
