// The VO accuracy target on real data: kitti07-mini (160 frames, 90.6 m), Sim(3)-aligned ATE <= 0.20 m and
// no tracking loss, with the default options (nothing tuned per sequence).
#include <cstdlib>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/sfm/run.h"

namespace covis::sfm {
namespace {

TEST(KittiAccuracy, Kitti07MiniWithinTwentyCentimetres) {
  const auto dir = FindDataFile("kitti07-mini");
  if (!dir) GTEST_SKIP() << "kitti07-mini not found under " << DataDir();
  RunOptions o;
  o.data = dir->string();
  if (const char* out = std::getenv("COVIS_SFM_OUT")) {  // keep the run's outputs for inspection
    o.out = out;
    o.force = true;
  }
  const RunReport r = RunSfm(o);
  std::printf("%s", FormatReport(r).c_str());
  if (std::getenv("COVIS_SFM_EVENTS")) {
    for (const std::string& e : r.events) std::printf("  event: %s\n", e.c_str());
  }
  EXPECT_FALSE(r.failed);
  EXPECT_EQ(r.lost, 0);
  ASSERT_TRUE(r.ate.has_value());
  EXPECT_EQ(r.ate->pairs, 160);
  EXPECT_LE(r.ate->translation.rmse, 0.20);
}

}  // namespace
}  // namespace covis::sfm
