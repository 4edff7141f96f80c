#pragma once
// Golden comparison of one orb_level_accel run and the level-chain driver shared by the default and the slow
// suites.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "tests/cosim/orb_level/orb_level_harness.h"

namespace covis::test {

struct LevelReport {
  int level = 0;
  cv::Size size;
  uint64_t cycles = 0;        // the IP's CYCLES register
  uint64_t pixels = 0;
  uint32_t corners = 0;
  uint64_t bytes_read = 0, bytes_written = 0;
};

// Runs every level of cv::ORB's pyramid for `gray` (8 levels, threshold / edge as given) through the RTL, each
// level's input being the RTL's own output of the level before, and EXPECTs at every level: status 0, corners ==
// DetectOrbLevelCorners, blur == GaussianBlur7, next == ResizeLinearExact. Returns one report per level.
std::vector<LevelReport> RunAndCheckChain(OrbLevelHarness& harness, const cv::Mat& gray, int threshold, int edge,
                                          const std::string& label);

// Expects one level's outputs to equal the golden model's; `label` names the case in failure messages.
void ExpectLevelMatchesGolden(const OrbLevelRun& run, const OrbLevelResult& result, const std::string& label);

}  // namespace covis::test
