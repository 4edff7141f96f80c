// The long FAST cosimulation sweeps (label slow): every real image at t = 7 and 40, and every real image at t = 20
// under seeded TVALID gaps and TREADY back-pressure. The default suite (fast_twin_test) covers subsets of these.

#include <gtest/gtest.h>

#include "sim/fast/fast_twin.h"
#include "sw/core/data_dir.h"
#include "tests/cosim/fast/fast_twin_cases.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

TEST(FastTwinSweepTest, AllRealImagesAtThresholds7And40) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  sim::FastTwin twin;
  for (const auto& img : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(img.path);
    ASSERT_FALSE(gray.empty()) << img.path;
    for (int t : {7, 40}) test::ExpectGoldenHlsRtlEqual(gray, t, {}, &twin, img.name);
  }
}

TEST(FastTwinSweepTest, AllRealImagesUnderGapsAndBackpressure) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  sim::TwinOptions o;
  o.valid_gap = 0.25;
  o.backpressure = 0.5;
  o.seed = 2026;
  sim::FastTwin twin(o);
  for (const auto& img : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(img.path);
    ASSERT_FALSE(gray.empty()) << img.path;
    test::ExpectGoldenHlsRtlEqual(gray, 20, o, &twin, img.name);
  }
}

}  // namespace
}  // namespace covis
