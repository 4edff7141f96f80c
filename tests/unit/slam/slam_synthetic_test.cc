// The whole pipeline on the project's rendered RGB-D sequence (known trajectory, TUM layout, registered depth).
#include <gtest/gtest.h>

#include "sw/slam/run.h"
#include "sw/synth/synth_sequence.h"
#include "tests/unit/slam/slam_test_support.h"

namespace covis::slam {
namespace {
namespace fs = std::filesystem;

TEST(SlamSynthetic, TracksEveryFrameAndWritesEveryOutput) {
  const fs::path data = test::FreshDir("synth");
  synth::SynthOptions s;
  s.frames = 30;
  s.seed = 4;
  s.force = true;
  synth::WriteSynthSequence(data, s);
  RunOptions o;
  o.data = data;
  o.out = test::FreshDir("synth_out");
  o.slam.front_end.accel.backend = accel::Backend::kOff;
  const RunReport r = RunSlam(o);
  std::printf("%s", FormatReport(r).c_str());
  EXPECT_EQ(r.frames, 30);
  EXPECT_EQ(r.lost, 0) << FormatReport(r);
  EXPECT_GE(r.keyframes, 3);
  ASSERT_TRUE(r.ate.has_value());
  EXPECT_EQ(r.ate->pairs, 30);
  // The 5.7 m path in 30 frames (19 cm per frame), noise-free depth: measured 12 mm, 0.2 % of the path.
  EXPECT_LT(r.ate->translation.rmse, 0.004 * r.ground_truth_length) << FormatReport(r);
  for (const char* f : {"trajectory.tum", "pose_graph.g2o", "map.ply", "map.bt", "stages.csv", "stages.json", "stages.png", "trajectory.png", "frames.csv", "report.txt"}) {
    EXPECT_TRUE(fs::exists(o.out / f)) << f;
    EXPECT_GT(fs::file_size(o.out / f), 0u) << f;
  }
  EXPECT_GT(r.map_points, 1000u);
  EXPECT_GT(r.occupied_leaves, 10u);
}

}  // namespace
}  // namespace covis::slam
