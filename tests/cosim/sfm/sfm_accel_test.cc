// The accelerated path of the SfM pipeline (--accel sim: covis::Orb and covis::Matcher in the PL twin) against the
// software path on short sequences: a generated one (no data needed) and the first KITTI frames. Every kernel is
// bit-exact, so poses, map and outputs must be identical, and the accelerated table must give fabric time.
#include <unistd.h>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/synth/synth_sequence.h"
#include "tests/cosim/sfm/sfm_accel_compare.h"

namespace covis::sfm {
namespace {
namespace fs = std::filesystem;

fs::path Scratch(const std::string& name) {
  return fs::temp_directory_path() / ("covis_sfm_accel_" + name + "_" + std::to_string(::getpid()));
}

TEST(SfmAccel, GeneratedSequenceTwinPathEqualsSoftwarePath) {
  const fs::path dir = Scratch("synth");
  fs::remove_all(dir);
  synth::SynthOptions s;
  s.frames = 6;
  s.seed = 5;
  synth::WriteSynthSequence(dir / "data", s);
  const test::TwoPaths runs = test::RunBothPaths((dir / "data").string(), 0, dir / "out");
  std::printf("%s", FormatReport(runs.accelerated).c_str());
  EXPECT_GT(runs.accelerated.tracked, 0);
  test::ExpectIdenticalPaths(runs);
  test::ExpectFabricTable(runs.accelerated);
  fs::remove_all(dir);
}

TEST(SfmAccel, FirstKittiFramesTwinPathEqualsSoftwarePath) {
  const auto kitti = FindDataFile("kitti07-mini");
  if (!kitti) GTEST_SKIP() << "kitti07-mini not found under " << DataDir();
  const fs::path dir = Scratch("kitti");
  // 10 frames: the map is initialised on frames 3-6, so the later ones are tracked by PnP against it and refined
  // by bundle adjustment -- every stage of the table runs.
  const test::TwoPaths runs = test::RunBothPaths(kitti->string(), 10, dir);
  std::printf("%s", FormatReport(runs.accelerated).c_str());
  EXPECT_EQ(runs.accelerated.frames, 10);
  EXPECT_GT(runs.accelerated.tracked, 3);
  test::ExpectIdenticalPaths(runs);
  test::ExpectFabricTable(runs.accelerated);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace covis::sfm
