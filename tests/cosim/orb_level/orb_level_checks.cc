#include "tests/cosim/orb_level/orb_level_checks.h"

#include <gtest/gtest.h>

#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/linear_exact_resize.h"
#include "sw/orb/orb_accel_engine.h"
#include "sw/orb/orb_frame_plan.h"
#include "sw/orb/orb_golden.h"

namespace covis::test {

namespace {
int CountDiff(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size()) return -1;
  return cv::countNonZero(a != b);
}
}  // namespace

void ExpectLevelMatchesGolden(const OrbLevelRun& run, const OrbLevelResult& result, const std::string& label) {
  ASSERT_TRUE(result.irq) << label << ": no interrupt";
  EXPECT_EQ(result.status, 0u) << label;
  OrbOptions options;
  options.fast_threshold = run.threshold;
  options.edge_threshold = std::max(run.edge, kOrbMinEdgeThreshold);
  std::vector<FastCorner> golden;
  if (run.edge >= kOrbMinEdgeThreshold) {
    golden = DetectOrbLevelCorners(run.level, cv::Mat(), options);
  } else {
    // Below ORB's minimum edge the golden ORB options refuse; the corner set is cv::FAST's with the same window.
    FastOptions fast;
    fast.threshold = run.threshold;
    for (const FastCorner& c : DetectFast9(run.level, fast)) {
      if (c.x >= run.edge && c.x < run.level.cols - run.edge && c.y >= run.edge && c.y < run.level.rows - run.edge) {
        golden.push_back(c);
      }
    }
  }
  EXPECT_EQ(result.corner_count, golden.size()) << label;
  EXPECT_TRUE(result.corners == golden) << label << ": corner records differ (" << result.corners.size() << " vs "
                                        << golden.size() << ")";
  EXPECT_EQ(CountDiff(result.blur, GaussianBlur7(run.level)), 0) << label << ": blurred pixels differ";
  if (run.next_size.width > 0) {
    EXPECT_EQ(CountDiff(result.next, ResizeLinearExact(run.level, run.next_size)), 0)
        << label << ": next-level pixels differ";
  }
}

std::vector<LevelReport> RunAndCheckChain(OrbLevelHarness& harness, const cv::Mat& gray, int threshold, int edge,
                                          const std::string& label) {
  OrbOptions options;
  options.fast_threshold = threshold;
  options.edge_threshold = edge;
  const OrbFramePlan plan = MakeOrbFramePlan(gray.size(), options);
  std::vector<LevelReport> reports;
  cv::Mat level = gray;
  for (const OrbLevelPlan& lp : plan.levels) {
    OrbLevelRun run;
    run.level = level;
    run.threshold = threshold;
    run.edge = edge;
    run.next_size = lp.next_size;
    run.coefs = orb_frame::CoefWords(lp.resize_taps);
    const OrbLevelResult result = harness.RunLevel(run);
    const std::string where = label + " level " + std::to_string(lp.level);
    ExpectLevelMatchesGolden(run, result, where);
    if (::testing::Test::HasFailure()) return reports;
    reports.push_back(LevelReport{lp.level, level.size(), result.cycles, uint64_t(level.total()),
                                  result.corner_count, result.bytes_read, result.bytes_written});
    if (lp.next_size.width == 0) break;
    level = result.next.clone();  // chain on the RTL's own output
  }
  return reports;
}

}  // namespace covis::test
