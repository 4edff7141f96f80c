// The slow sweep of orb_level_accel against the golden model: every real image of the data set (graf1-6, box,
// box_in_scene, all KITTI frames, the RGB-D pair), all 8 levels chained through the RTL, under seeded random DDR
// stalls, at thresholds 20 and 7 (7 gives many corners and near-capacity corner traffic).

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "tests/cosim/orb_level/orb_level_checks.h"
#include "tests/support/test_data.h"

namespace covis::test {
namespace {

TEST(OrbLevelRtlSweepTest, AllRealImagesUnderStalls) {
  const auto images = AllRealImages();
  COVIS_REQUIRE_DATA(images);
  uint64_t seed = 100;
  for (const auto& image : images) {
    const cv::Mat gray = LoadGrayOrEmpty(image.path);
    ASSERT_FALSE(gray.empty()) << image.name;
    for (const int threshold : {20, 7}) {
      sim::DdrOptions ddr;
      ddr.SetAllStalls(0.25, seed++);
      OrbLevelHarness harness(ddr);
      const auto reports = RunAndCheckChain(harness, gray, threshold, 31, image.name);
      ASSERT_FALSE(HasFailure()) << image.name << " t=" << threshold;
      uint64_t cycles = 0;
      for (const auto& r : reports) cycles += r.cycles;
      std::printf("[ cycles   ] %s t=%d: %zu levels, %llu cycles under stalls 0.25\n", image.name.c_str(),
                  threshold, reports.size(), static_cast<unsigned long long>(cycles));
    }
  }
}

}  // namespace
}  // namespace covis::test
