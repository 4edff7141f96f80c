// orb_level_accel RTL (hw/ip/orb) against the golden model: corners before the mask (DetectOrbLevelCorners),
// GaussianBlur7 and ResizeLinearExact, on real images with every pyramid level chained through the RTL's own
// output, with and without seeded random DDR stalls, plus odd synthetic sizes and the error paths. The full real
// data set is in orb_level_rtl_sweep_test (label slow).

#include <cstdio>
#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "drivers/orb/orb_records.h"
#include "regs/orb_level_regs.h"
#include "sw/orb/linear_exact_resize.h"
#include "tests/cosim/orb_level/orb_level_checks.h"
#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis::test {
namespace {

namespace regs = covis::regs::orb_level;

sim::DdrOptions Stalls(double p, uint64_t seed) {
  sim::DdrOptions ddr;
  ddr.SetAllStalls(p, seed);
  return ddr;
}

void PrintReports(const std::string& name, const std::vector<LevelReport>& reports) {
  uint64_t total = 0, pixels = 0;
  for (const LevelReport& r : reports) {
    std::printf("[ cycles   ] %s level %d %dx%d: %llu cycles (%.4f cycles/pixel), %u corners, %llu B read, "
                "%llu B written\n",
                name.c_str(), r.level, r.size.width, r.size.height, static_cast<unsigned long long>(r.cycles),
                double(r.cycles) / double(r.pixels), r.corners, static_cast<unsigned long long>(r.bytes_read),
                static_cast<unsigned long long>(r.bytes_written));
    total += r.cycles;
    pixels += r.pixels;
  }
  std::printf("[ cycles   ] %s all levels: %llu cycles = %.3f ms at 150 MHz (simulated fabric time), %.4f "
              "cycles/pixel\n",
              name.c_str(), static_cast<unsigned long long>(total), double(total) / 150e3,
              double(total) / double(pixels));
}

std::vector<uint32_t> CoefWords(cv::Size src, cv::Size dst) {
  std::vector<uint32_t> words;
  const LinearExactAxis cols = MakeLinearExactAxis(src.width, dst.width);
  const LinearExactAxis rows = MakeLinearExactAxis(src.height, dst.height);
  for (int d = 0; d < dst.width; ++d) words.push_back(drivers::PackOrbResizeCoef(cols.index0[d], cols.weight1[d]));
  for (int d = 0; d < dst.height; ++d) words.push_back(drivers::PackOrbResizeCoef(rows.index0[d], rows.weight1[d]));
  return words;
}

// Noise plus bright squares: corners everywhere, values at both ends of the range.
cv::Mat Synthetic(cv::Size size, uint32_t seed) {
  cv::Mat image(size, CV_8UC1);
  std::mt19937 rng(seed);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) image.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() % 64 + 96);
  }
  for (int k = 0; k < size.area() / 60; ++k) {
    const int x = int(rng() % size.width), y = int(rng() % size.height);
    cv::rectangle(image, cv::Rect(x, y, 3, 3), cv::Scalar(k % 2 ? 255 : 0), cv::FILLED);
  }
  return image;
}

TEST(OrbLevelRtlTest, SyntheticOddSizesUnderStalls) {
  // Widths that are not multiples of 8 (partial words, row ends inside a word), the minimum size 7, rows that
  // cross 4 KiB pages (stride 4104 at width 4096 is out of range; 1000-wide rows straddle pages regularly).
  const cv::Size sizes[] = {{7, 7}, {37, 23}, {64, 48}, {101, 77}, {1000, 9}};
  uint64_t seed = 1;
  for (const cv::Size size : sizes) {
    OrbLevelHarness harness(Stalls(0.3, seed));
    OrbLevelRun run;
    run.level = Synthetic(size, uint32_t(seed));
    run.threshold = 10;
    run.edge = 3;
    run.next_size = cv::Size(std::max(1, int(size.width / 1.2 + 0.5)), std::max(1, int(size.height / 1.2 + 0.5)));
    run.coefs = CoefWords(size, run.next_size);
    const OrbLevelResult result = harness.RunLevel(run);
    ExpectLevelMatchesGolden(run, result, std::to_string(size.width) + "x" + std::to_string(size.height));
    EXPECT_GT(harness.ddr().stall_cycles(1), 0u) << "the stalls were not on";
    ++seed;
  }
}

TEST(OrbLevelRtlTest, Graf1AllLevelsUnderStalls) {
  const auto images = AllRealImages();
  COVIS_REQUIRE_DATA(images);
  cv::Mat gray;
  for (const auto& image : images) {
    if (image.name == "graf1") gray = LoadGrayOrEmpty(image.path);
  }
  if (gray.empty()) GTEST_SKIP() << "graf1 not found under " << DataDir();
  OrbLevelHarness harness(Stalls(0.2, 7));
  const auto reports = RunAndCheckChain(harness, gray, 20, 31, "graf1 (stalls 0.2)");
  EXPECT_EQ(reports.size(), 8u);
  PrintReports("graf1 (stalls 0.2)", reports);
}

TEST(OrbLevelRtlTest, KittiFrameAllLevels) {
  const auto frames = KittiFrames(1);
  COVIS_REQUIRE_DATA(frames);
  const cv::Mat gray = LoadGrayOrEmpty(frames[0].path);
  ASSERT_FALSE(gray.empty());
  OrbLevelHarness harness{sim::DdrOptions{}};
  const auto reports = RunAndCheckChain(harness, gray, 20, 31, frames[0].name);
  EXPECT_EQ(reports.size(), 8u);
  PrintReports(frames[0].name + " (no stalls)", reports);
  // One pixel per clock: the pass costs the pixels plus 3 flush lines, the table read and a few control cycles.
  for (const LevelReport& r : reports) {
    EXPECT_LT(r.cycles, r.pixels + 4ull * r.size.width + 2000) << "level " << r.level;
  }
}

TEST(OrbLevelRtlTest, BadArgumentsTouchNoMemory) {
  OrbLevelHarness harness{sim::DdrOptions{}};
  OrbLevelRun run;
  run.level = Synthetic({40, 30}, 3);
  run.width_override = 6;  // below MIN_SIZE
  OrbLevelResult result = harness.RunLevel(run);
  ASSERT_TRUE(result.irq);
  EXPECT_EQ(result.status, regs::kStatusBadSize);
  EXPECT_EQ(result.bytes_read + result.bytes_written, 0u);

  run.width_override = -1;
  run.src_addr_offset = 4;
  result = harness.RunLevel(run);
  ASSERT_TRUE(result.irq);
  EXPECT_EQ(result.status, regs::kStatusBadAlign);
  EXPECT_EQ(result.bytes_read + result.bytes_written, 0u);

  run.src_addr_offset = 0;
  run.threshold = 256;
  result = harness.RunLevel(run);
  ASSERT_TRUE(result.irq);
  EXPECT_EQ(result.status, regs::kStatusBadSize);
}

TEST(OrbLevelRtlTest, BadCoefficientTableStopsBeforeThePass) {
  OrbLevelHarness harness{sim::DdrOptions{}};
  OrbLevelRun run;
  run.level = Synthetic({40, 30}, 4);
  run.next_size = {33, 25};
  run.coefs = CoefWords(run.level.size(), run.next_size);
  run.coefs[5] = drivers::PackOrbResizeCoef(39, 10);  // index0 + 1 outside the 40-wide source
  OrbLevelResult result = harness.RunLevel(run);
  ASSERT_TRUE(result.irq);
  EXPECT_EQ(result.status, regs::kStatusBadSize);
  EXPECT_EQ(result.bytes_read, 8u * ((33 + 25 + 1) / 2)) << "only the table may be read";
  EXPECT_EQ(result.bytes_written, 0u);

  run.coefs = CoefWords(run.level.size(), run.next_size);
  run.coefs[33 + 4] = run.coefs[33 + 3];  // two output rows formed on the same source row
  result = harness.RunLevel(run);
  EXPECT_EQ(result.status, regs::kStatusBadSize);
  EXPECT_EQ(result.bytes_written, 0u);

  // The same harness still runs a good table afterwards (nothing stuck from the refused runs).
  run.coefs = CoefWords(run.level.size(), run.next_size);
  result = harness.RunLevel(run);
  ExpectLevelMatchesGolden(run, result, "good table after bad ones");
}

TEST(OrbLevelRtlTest, CornerCapacityOverflow) {
  OrbLevelHarness harness{sim::DdrOptions{}};
  OrbLevelRun run;
  run.level = Synthetic({64, 48}, 5);
  run.threshold = 10;
  run.edge = 3;
  const OrbLevelResult all = harness.RunLevel(run);
  ASSERT_TRUE(all.irq);
  ASSERT_GT(all.corner_count, 4u);
  run.corner_capacity = 3;  // odd: the last word is half written
  const OrbLevelResult some = harness.RunLevel(run);
  ASSERT_TRUE(some.irq);
  EXPECT_EQ(some.status, regs::kStatusOverflow);
  EXPECT_EQ(some.corner_count, all.corner_count);
  ASSERT_EQ(some.corners.size(), 3u);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(some.corners[i], all.corners[i]);
  // The record after the last one written is untouched (still the 4th record of the first run).
  uint32_t fourth = 0;
  harness.ddr().Read(OrbLevelHarness::kCorners + 12, reinterpret_cast<uint8_t*>(&fourth), 4);
  const drivers::OrbCornerRecord r = drivers::UnpackOrbCorner(fourth);
  EXPECT_EQ((FastCorner{r.x, r.y, r.score}), all.corners[3]);
}

TEST(OrbLevelRtlTest, SlaveErrorIsReportedAndTheRunCompletes) {
  OrbLevelHarness harness{sim::DdrOptions{}};
  harness.ddr().faults().slverr_begin = OrbLevelHarness::kBlur;
  harness.ddr().faults().slverr_end = OrbLevelHarness::kBlur + 64;
  OrbLevelRun run;
  run.level = Synthetic({64, 48}, 6);
  run.threshold = 10;
  run.edge = 3;
  const OrbLevelResult result = harness.RunLevel(run);
  ASSERT_TRUE(result.irq) << "an error response must not hang the IP";
  EXPECT_EQ(result.status, regs::kStatusAxiError);
  harness.ddr().faults().slverr_end = 0;
  const OrbLevelResult clean = harness.RunLevel(run);
  ExpectLevelMatchesGolden(run, clean, "after the error");
  EXPECT_EQ(result.corners, clean.corners);
}

TEST(OrbLevelRtlTest, NoResizeWritesNothingAtNext) {
  OrbLevelHarness harness{sim::DdrOptions{}};
  const std::vector<uint8_t> sentinel(4096, 0xA5);
  harness.ddr().Write(OrbLevelHarness::kNext, sentinel.data(), sentinel.size());
  OrbLevelRun run;
  run.level = Synthetic({50, 40}, 8);
  const OrbLevelResult result = harness.RunLevel(run);
  ExpectLevelMatchesGolden(run, result, "next_width 0");
  std::vector<uint8_t> after(4096);
  harness.ddr().Read(OrbLevelHarness::kNext, after.data(), after.size());
  EXPECT_EQ(after, sentinel);
}

TEST(OrbLevelRtlTest, IdentifiesItself) {
  OrbLevelHarness harness{sim::DdrOptions{}};
  EXPECT_EQ(harness.ReadReg(regs::kId), regs::kIdValue);
  EXPECT_EQ(harness.ReadReg(regs::kVersion), regs::kVersionValue);
  EXPECT_EQ(harness.ReadReg(regs::kMaxWidth), 2048u);
  EXPECT_EQ(harness.ReadReg(regs::kMaxHeight), 2048u);
}

}  // namespace
}  // namespace covis::test
