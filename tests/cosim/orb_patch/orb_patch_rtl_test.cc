// orb_patch_accel RTL (hw/ip/orb/rtl/orb_patch_*.sv) against the golden model, Verilated, on sim::DdrModel:
// Harris (mode 0) == HarrisScore, describe (mode 1) == IntensityMoments + QuantizeOrbAngle + ComputeSteeredBrief, and
// the whole ARM-side frame flow (SelectOrbCandidates -> mode 0 -> SelectOrbByHarris -> mode 1 -> AssembleOrbFeatures)
// == ExtractOrbGolden, on real images, with and without random back-pressure; plus bad keypoints, bad arguments and
// bus errors. Cycle counts per keypoint are printed (and recorded as test properties).
#include <algorithm>
#include <cstring>
#include <iostream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "regs/orb_patch_regs.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/harris_score.h"
#include "sw/orb/orb_frame_plan.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/orb_select.h"
#include "sw/orb/orientation.h"
#include "sw/orb/steered_brief.h"
#include "tests/cosim/orb_patch/orb_patch_flow.h"
#include "tests/cosim/orb_patch/orb_patch_harness.h"
#include "tests/support/test_data.h"

namespace covis::test {
namespace {

namespace regs = covis::regs::orb_patch;

// ------------------------------------------------------------------------------------------------ registers

TEST(OrbPatchRtlTest, RegisterMapIdentifiesTheIp) {
  OrbPatchRtl rtl(Options(0.0, 1));
  EXPECT_EQ(rtl.Read32(regs::kId), regs::kIdValue);
  EXPECT_EQ(rtl.Read32(regs::kVersion), regs::kVersionValue);
  EXPECT_EQ(rtl.Read32(regs::kCtrl) & regs::kCtrlIdle, regs::kCtrlIdle);
  uint32_t v = 0;
  EXPECT_EQ(rtl.Read32(0x7C, &v), 2) << "unmapped word answers SLVERR";
  EXPECT_EQ(rtl.Write32(regs::kMode, 1), 0);
  EXPECT_EQ(rtl.Read32(regs::kMode), 1u);
}

// ------------------------------------------------------------------------------------------------ real images

TEST(OrbPatchRtlTest, HarrisEqualsGoldenOnGraf1Levels) {
  const auto images = AllRealImages();
  COVIS_REQUIRE_DATA(images);
  const cv::Mat gray = LoadGrayOrEmpty(images.front().path);  // graf1
  ASSERT_FALSE(gray.empty());
  OrbOptions options;
  const std::vector<cv::Mat> pyramid = BuildOrbPyramid(gray, options);
  OrbPatchRtl rtl(Options(0.0, 2));
  for (int k : {0, 3, 6}) {
    // Every corner of the level (a superset of the 2N candidates the ORB flow sends).
    const std::vector<FastCorner> corners = DetectOrbLevelCorners(pyramid[k], cv::Mat(), options);
    ASSERT_FALSE(corners.empty());
    const LevelSetup s = Upload(rtl, pyramid[k], false, 1);
    OrbPatchRun run;
    const std::vector<int64_t> h = RunHarris(rtl, s, Records(corners), &run);
    EXPECT_EQ(run.status, 0u);
    size_t mismatches = 0;
    for (size_t i = 0; i < corners.size(); ++i) {
      if (h[i] != HarrisScore(pyramid[k], corners[i].x, corners[i].y)) ++mismatches;
    }
    EXPECT_EQ(mismatches, 0u) << "level " << k << ", " << corners.size() << " corners";
    EXPECT_EQ(run.bytes_written, corners.size() * 8);
    Report("graf1_level" + std::to_string(k) + "_harris", run, corners.size());
  }
}

TEST(OrbPatchRtlTest, DescribeEqualsGoldenOnGraf1AllLevels) {
  const auto images = AllRealImages();
  COVIS_REQUIRE_DATA(images);
  const cv::Mat gray = LoadGrayOrEmpty(images.front().path);
  ASSERT_FALSE(gray.empty());
  OrbOptions options;
  options.nfeatures = 1000;
  const OrbFeatures golden = ExtractOrbGolden(gray, cv::Mat(), options);
  const std::vector<cv::Mat> pyramid = BuildOrbPyramid(gray, options);
  OrbPatchRtl rtl(Options(0.0, 3));
  size_t total = 0;
  for (int k = 0; k < options.nlevels; ++k) {
    std::vector<OrbKeypoint> kps;
    std::vector<int> rows;
    for (size_t i = 0; i < golden.keypoints.size(); ++i) {
      if (golden.keypoints[i].level == k) {
        kps.push_back(golden.keypoints[i]);
        rows.push_back(static_cast<int>(i));
      }
    }
    if (kps.empty()) continue;
    const LevelSetup s = Upload(rtl, pyramid[k], true, static_cast<uint32_t>(k % 2));
    OrbPatchRun run;
    const std::vector<OrbDescribeRecord> got = RunDescribe(rtl, s, Records(kps), &run);
    EXPECT_EQ(run.status, 0u);
    for (size_t i = 0; i < kps.size(); ++i) {
      OrbDescribeRecord want;
      want.m10 = kps[i].moments.m10;
      want.m01 = kps[i].moments.m01;
      want.angle_bin = static_cast<uint8_t>(kps[i].angle_bin);
      std::memcpy(want.descriptor, golden.descriptors.ptr(rows[i]), kOrbDescriptorBytes);
      ASSERT_TRUE(SameRecord(got[i], want)) << "level " << k << " keypoint (" << kps[i].x << ", " << kps[i].y << ")";
    }
    total += kps.size();
    if (k == 0) Report("graf1_level0_describe", run, kps.size());
  }
  EXPECT_GE(total, 900u);
}

TEST(OrbPatchRtlTest, FrameFlowEqualsExtractOrbGoldenOnKittiWithBackPressure) {
  const auto frames = KittiFrames(1);
  COVIS_REQUIRE_DATA(frames);
  const cv::Mat gray = LoadGrayOrEmpty(frames.front().path);
  ASSERT_FALSE(gray.empty());
  OrbOptions options;
  options.nfeatures = 1000;
  // The DDR model's own seeded stalls on all five channels (sim/pl DdrOptions).
  OrbPatchRtlOptions o = Options(0.0, 4);
  o.ddr.SetAllStalls(0.3, 4);
  OrbPatchRtl rtl(o);
  FlowCycles c;
  const OrbFeatures got = ExtractWithRtl(rtl, gray, options, &c);
  ExpectSameFeatures(got, ExtractOrbGolden(gray, cv::Mat(), options), frames.front().name);
  std::cout << "[orb_patch cycles] " << frames.front().name << " 1000 features, DDR stalls 0.3: Harris "
            << c.harris_keypoints << " candidates " << c.harris_cycles << " cycles ("
            << double(c.harris_cycles) / double(c.harris_keypoints) << "/kp), describe " << c.describe_keypoints
            << " keypoints " << c.describe_cycles << " cycles ("
            << double(c.describe_cycles) / double(c.describe_keypoints) << "/kp)\n";
}

TEST(OrbPatchRtlTest, FrameFlowEqualsExtractOrbGoldenOnGraf1) {
  const auto images = AllRealImages();
  COVIS_REQUIRE_DATA(images);
  const cv::Mat gray = LoadGrayOrEmpty(images.front().path);
  ASSERT_FALSE(gray.empty());
  OrbOptions options;
  options.nfeatures = 1000;
  OrbPatchRtl rtl(Options(0.0, 5));
  FlowCycles c;
  const OrbFeatures got = ExtractWithRtl(rtl, gray, options, &c);
  ExpectSameFeatures(got, ExtractOrbGolden(gray, cv::Mat(), options), "graf1");
  std::cout << "[orb_patch cycles] graf1 1000 features, no stalls: Harris " << c.harris_keypoints
            << " candidates " << c.harris_cycles << " cycles ("
            << double(c.harris_cycles) / double(c.harris_keypoints) << "/kp), describe " << c.describe_keypoints
            << " keypoints " << c.describe_cycles << " cycles ("
            << double(c.describe_cycles) / double(c.describe_keypoints) << "/kp), " << c.bytes_read
            << " B read\n";
  RecordProperty("graf1_harris_cycles", std::to_string(c.harris_cycles));
  RecordProperty("graf1_describe_cycles", std::to_string(c.describe_cycles));
}

// ------------------------------------------------------------------------------------------------ edge cases

// A synthetic level (noise) with keypoints at, just inside and just outside the bounds of both modes.
TEST(OrbPatchRtlTest, BadKeypointsGetZeroRecordsAndTheStatusBit) {
  cv::Mat level(97, 133, CV_8UC1);
  cv::RNG rng(7);
  rng.fill(level, cv::RNG::UNIFORM, 0, 256);
  OrbPatchRtl rtl(Options(0.2, 6));
  const LevelSetup s = Upload(rtl, level, true, 0);
  const int w = level.cols, h = level.rows;
  struct P {
    int x, y;
  };
  // Harris bound: 4 <= x < w - 4; describe bound: 18 <= x < w - 18 (same for y).
  const std::vector<P> points = {{4, 4},      {3, 50},     {50, 3},      {w - 5, h - 5}, {w - 4, 50}, {50, h - 4},
                                 {18, 18},    {17, 40},    {40, 17},     {w - 19, h - 19}, {w - 18, 40}, {40, h - 18},
                                 {4000, 10},  {10, 4000},  {w / 2, h / 2}, {0, 0},        {w - 1, h - 1}};
  OrbPatchRun run;
  const std::vector<int64_t> harris = RunHarris(rtl, s, Records(points), &run);
  EXPECT_EQ(run.status, regs::kStatusBadKeypoint);
  for (size_t i = 0; i < points.size(); ++i) {
    const P& p = points[i];
    const bool inside = p.x >= 4 && p.y >= 4 && p.x < w - 4 && p.y < h - 4;
    EXPECT_EQ(harris[i], inside ? HarrisScore(level, p.x, p.y) : 0) << "(" << p.x << ", " << p.y << ")";
  }
  const std::vector<OrbDescribeRecord> described = RunDescribe(rtl, s, Records(points), &run);
  EXPECT_EQ(run.status, regs::kStatusBadKeypoint);
  for (size_t i = 0; i < points.size(); ++i) {
    const P& p = points[i];
    const bool inside = p.x >= 18 && p.y >= 18 && p.x < w - 18 && p.y < h - 18;
    const OrbDescribeRecord want = inside ? GoldenDescribe(s, p.x, p.y) : OrbDescribeRecord{};
    EXPECT_TRUE(SameRecord(described[i], want)) << "(" << p.x << ", " << p.y << ")";
  }
  // A clean run afterwards clears the bit.
  const std::vector<P> good = {{w / 2, h / 2}, {20, 20}};
  RunDescribe(rtl, s, Records(good), &run);
  EXPECT_EQ(run.status, 0u);
}

TEST(OrbPatchRtlTest, BadArgumentsEndTheRunWithoutMemoryTraffic) {
  cv::Mat level(64, 64, CV_8UC1, cv::Scalar(9));
  OrbPatchRtl rtl(Options(0.0, 7));
  const LevelSetup s = Upload(rtl, level, true, 0);
  WriteKeypoints(rtl, {PackOrbCorner(30, 30, 0)});
  struct Case {
    const char* what;
    OrbPatchArgs args;
    uint32_t status;
  };
  std::vector<Case> cases;
  auto base = [&](uint32_t mode) { return ArgsFor(s, mode, 1); };
  cases.push_back({"mode 2", base(2), regs::kStatusBadMode});
  { auto a = base(0); a.width = 0; cases.push_back({"width 0", a, regs::kStatusBadSize}); }
  { auto a = base(1); a.height = 4096; cases.push_back({"height 4096", a, regs::kStatusBadSize}); }
  { auto a = base(0); a.level_stride = 56; cases.push_back({"stride < width", a, regs::kStatusBadSize}); }
  { auto a = base(1); a.blur_stride = 32; cases.push_back({"blur stride < width", a, regs::kStatusBadSize}); }
  { auto a = base(0); a.level_addr += 4; cases.push_back({"level address", a, regs::kStatusBadAlign}); }
  { auto a = base(1); a.blur_addr += 2; cases.push_back({"blur address", a, regs::kStatusBadAlign}); }
  { auto a = base(0); a.level_stride += 4; cases.push_back({"stride", a, regs::kStatusBadAlign}); }
  { auto a = base(0); a.kp_addr += 4; cases.push_back({"keypoint address", a, regs::kStatusBadAlign}); }
  { auto a = base(1); a.out_addr += 1; cases.push_back({"output address", a, regs::kStatusBadAlign}); }
  { auto a = base(0); a.blur_addr += 2; cases.push_back({"blur address unused by mode 0", a, 0}); }
  for (const Case& c : cases) {
    const OrbPatchRun run = rtl.Run(c.args);
    EXPECT_EQ(run.status, c.status) << c.what;
    if (c.status != 0) {
      EXPECT_EQ(run.bytes_read + run.bytes_written, 0u) << c.what;
      EXPECT_LT(run.cycles, 10u) << c.what;
    }
  }
  auto none = base(1);
  none.kp_count = 0;
  const OrbPatchRun run = rtl.Run(none);
  EXPECT_EQ(run.status, 0u);
  EXPECT_EQ(run.bytes_read + run.bytes_written, 0u);
}

TEST(OrbPatchRtlTest, BusErrorsAreReportedAndTheRunCompletes) {
  cv::Mat level(80, 80, CV_8UC1);
  cv::RNG rng(11);
  rng.fill(level, cv::RNG::UNIFORM, 0, 256);
  OrbPatchRtl rtl(Options(0.0, 8));
  const LevelSetup s = Upload(rtl, level, true, 0);
  const std::vector<uint32_t> kps = {PackOrbCorner(30, 30, 0), PackOrbCorner(40, 50, 0)};
  // SLVERR on the blurred rows of the second keypoint.
  rtl.ddr().faults().slverr_begin = kBlurAddr + 45ull * s.blur_stride;
  rtl.ddr().faults().slverr_end = kBlurAddr + 46ull * s.blur_stride;
  OrbPatchRun run;
  RunDescribe(rtl, s, kps, &run);
  EXPECT_EQ(run.status, regs::kStatusAxiError);
  // SLVERR on the records.
  rtl.ddr().faults().slverr_begin = kOutAddr;
  rtl.ddr().faults().slverr_end = kOutAddr + 8;
  RunHarris(rtl, s, kps, &run);
  EXPECT_EQ(run.status, regs::kStatusAxiError);
  rtl.ddr().faults() = sim::DdrFaults{};
  const std::vector<int64_t> h = RunHarris(rtl, s, kps, &run);
  EXPECT_EQ(run.status, 0u);
  EXPECT_EQ(h[1], HarrisScore(level, 40, 50));
}

TEST(OrbPatchRtlTest, HungMemoryTimesOut) {
  cv::Mat level(64, 64, CV_8UC1, cv::Scalar(3));
  OrbPatchRtlOptions o = Options(0.0, 9);
  o.timeout_cycles = 20000;
  OrbPatchRtl rtl(o);
  const LevelSetup s = Upload(rtl, level, false, 0);
  rtl.ddr().faults().hang_reads = true;
  OrbPatchRun run;
  EXPECT_THROW(RunHarris(rtl, s, {PackOrbCorner(30, 30, 0)}, &run), DeviceError);
}

}  // namespace
}  // namespace covis::test
