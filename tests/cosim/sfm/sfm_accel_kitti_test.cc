// The accelerated path on the whole of kitti07-mini (160 frames) against the software path: identical poses, map
// and outputs, and the per-stage table with detection and matching in fabric time. The twin simulates every
// ORB frame and every matcher call cycle by cycle: tens of minutes on a loaded 2-core machine (label slow).
// COVIS_SFM_ACCEL_OUT=DIR keeps the two runs' outputs (DIR/accelerated, DIR/software).
#include <unistd.h>

#include <cstdlib>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "tests/cosim/sfm/sfm_accel_compare.h"

namespace covis::sfm {
namespace {
namespace fs = std::filesystem;

TEST(SfmAccelKitti, WholeSequenceTwinPathEqualsSoftwarePath) {
  const auto kitti = FindDataFile("kitti07-mini");
  if (!kitti) GTEST_SKIP() << "kitti07-mini not found under " << DataDir();
  const char* keep = std::getenv("COVIS_SFM_ACCEL_OUT");
  const fs::path dir = keep ? fs::path(keep) : fs::temp_directory_path() / ("covis_sfm_accel_kitti_" +
                                                                            std::to_string(::getpid()));
  const test::TwoPaths runs = test::RunBothPaths(kitti->string(), 0, dir);
  std::printf("%s", FormatReport(runs.accelerated).c_str());
  EXPECT_EQ(runs.accelerated.frames, 160);
  test::ExpectIdenticalPaths(runs);
  test::ExpectFabricTable(runs.accelerated);
  if (!keep) fs::remove_all(dir);
}

}  // namespace
}  // namespace covis::sfm
