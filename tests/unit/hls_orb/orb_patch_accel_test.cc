// orb_patch_accel (hls/orb) as C-simulation against the golden phases: HarrisScore (mode 0), IntensityMoments +
// QuantizeOrbAngle + ComputeSteeredBrief (mode 1) on real keypoints of every level and on synthetic ones at every
// alignment; the ROM and the angle quantiser against the golden tables; the register-level error behaviour.
#include "hls/orb/orb_patch_accel.h"

#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "hls/orb/orb_angle.h"
#include "sim/orb/orb_csim.h"
#include "orb_brief_rom.h"
#include "sw/core/data_dir.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/harris_score.h"
#include "sw/orb/orb_accel_engine.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/orientation.h"
#include "sw/orb/retain_best.h"
#include "sw/orb/steered_brief.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

using sim::OrbBusMemory;
using sim::OrbPatchOutRegs;
using sim::OrbPatchRegs;
using sim::RunOrbDescribeOnImage;
using sim::RunOrbHarrisOnImage;
using sim::RunOrbPatchCsim;

cv::Mat Noise(int w, int h, uint32_t seed) {
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() >> 24);
  return m;
}

TEST(OrbPatchAccelTest, RomIsTheGoldenRotatedTable) {
  const auto& table = SteeredBriefTable();
  for (int bin = 0; bin < kOrbAngleBins; ++bin) {
    for (int i = 0; i < 256; ++i) {
      const unsigned e = kOrbBriefRom[bin * 256 + i];
      auto field = [&](int k) { const int v = (e >> (6 * k)) & 63; return v >= 32 ? v - 64 : v; };
      const SteeredTest& t = table[bin][i];
      ASSERT_EQ(field(0), t.dx1) << bin << " " << i;
      ASSERT_EQ(field(1), t.dy1) << bin << " " << i;
      ASSERT_EQ(field(2), t.dx2) << bin << " " << i;
      ASSERT_EQ(field(3), t.dy2) << bin << " " << i;
    }
  }
}

TEST(OrbPatchAccelTest, AngleQuantiserEqualsGolden) {
  for (int i = 0; i < 8; ++i) EXPECT_EQ(kOrbKernelTanQ43[i], kOrbTanQ43[i]);
  // Both sides of every boundary (the exact integer boundary from the golden table) for a spread of |m10|, in all
  // eight octants, plus random vectors and the axes.
  // |m| <= kOrbMomentBound < 2^20 and every tangent is below 1, so |m| * kOrbTanQ43[b] < 2^63 fits 64 bits (also on
  // 32-bit ARM, which has no 128-bit integer).
  static_assert(kOrbMomentBound < (1 << 20) && kOrbTanShift == 43);
  std::mt19937 rng(7);
  for (int trial = 0; trial < 4000; ++trial) {
    const int64_t ax = 1 + static_cast<int64_t>(rng() % static_cast<uint32_t>(kOrbMomentBound));
    for (int b = 0; b < 8; ++b) {
      ASSERT_LT(kOrbTanQ43[b], uint64_t{1} << kOrbTanShift);
      const int64_t ay = static_cast<int64_t>((static_cast<uint64_t>(ax) * kOrbTanQ43[b]) >> kOrbTanShift);
      for (int64_t d = -1; d <= 1; ++d) {
        const int64_t y = std::clamp<int64_t>(ay + d, 0, kOrbMomentBound);
        for (int s = 0; s < 8; ++s) {
          int m10 = static_cast<int>(s & 4 ? y : ax), m01 = static_cast<int>(s & 4 ? ax : y);
          if (s & 1) m10 = -m10;
          if (s & 2) m01 = -m01;
          ASSERT_EQ(static_cast<int>(OrbAngleBin(m10, m01)), QuantizeOrbAngle(m10, m01)) << m10 << ", " << m01;
        }
      }
    }
    const int m10 = static_cast<int>(rng() % (2 * kOrbMomentBound + 1)) - kOrbMomentBound;
    const int m01 = static_cast<int>(rng() % (2 * kOrbMomentBound + 1)) - kOrbMomentBound;
    ASSERT_EQ(static_cast<int>(OrbAngleBin(m10, m01)), QuantizeOrbAngle(m10, m01)) << m10 << ", " << m01;
  }
  for (int v : {0, 1, kOrbMomentBound}) {
    EXPECT_EQ(static_cast<int>(OrbAngleBin(v, 0)), QuantizeOrbAngle(v, 0));
    EXPECT_EQ(static_cast<int>(OrbAngleBin(0, v)), QuantizeOrbAngle(0, v));
    EXPECT_EQ(static_cast<int>(OrbAngleBin(-v, 0)), QuantizeOrbAngle(-v, 0));
    EXPECT_EQ(static_cast<int>(OrbAngleBin(0, -v)), QuantizeOrbAngle(0, -v));
  }
}

void ExpectDescribeEqualsGolden(const cv::Mat& level, const std::vector<OrbKeypoint>& kps, const std::string& what) {
  const cv::Mat blurred = GaussianBlur7(level);
  const std::vector<drivers::OrbDescribeRecord> records =
      RunOrbDescribeOnImage(level, blurred, orb_frame::ToRecords(kps));
  ASSERT_EQ(records.size(), kps.size()) << what;
  for (size_t i = 0; i < kps.size(); ++i) {
    const OrbMoments m = IntensityMoments(level, kps[i].x, kps[i].y);
    ASSERT_EQ(records[i].m10, m.m10) << what << " #" << i;
    ASSERT_EQ(records[i].m01, m.m01) << what << " #" << i;
    const int bin = QuantizeOrbAngle(m.m10, m.m01);
    ASSERT_EQ(records[i].angle_bin, bin) << what << " #" << i;
    uint8_t desc[32];
    ComputeSteeredBrief(blurred, kps[i].x, kps[i].y, bin, desc);
    ASSERT_EQ(0, std::memcmp(desc, records[i].descriptor, 32)) << what << " #" << i;
  }
}

// Real keypoints of every level: mode 0 on the level's 2N candidates, mode 1 on the N kept.
TEST(OrbPatchAccelTest, HarrisAndDescribeEqualGoldenOnRealImages) {
  std::vector<test::NamedImage> images;
  for (const auto& image : test::AllRealImages())
    if (image.name == "graf2" || image.name == "kitti07/000120" || image.name == "box_in_scene") images.push_back(image);
  COVIS_REQUIRE_DATA(images);
  OrbOptions options;
  options.nfeatures = 1000;
  const auto budgets = OrbLevelBudgets(options);
  std::vector<int> bins_seen(kOrbAngleBins, 0);
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    const auto pyramid = BuildOrbPyramid(gray, options);
    for (int k = 0; k < options.nlevels; ++k) {
      const auto corners = DetectOrbLevelCorners(pyramid[k], cv::Mat(), options);
      std::vector<int64_t> scores;
      for (const auto& c : corners) scores.push_back(c.score);
      std::vector<FastCorner> candidates;
      for (int i : RetainBest(scores, 2 * budgets[k])) candidates.push_back(corners[i]);
      uint32_t cycles = 0;
      const std::vector<int64_t> harris = RunOrbHarrisOnImage(pyramid[k], orb_frame::ToRecords(candidates), &cycles);
      ASSERT_EQ(harris.size(), candidates.size());
      for (size_t i = 0; i < candidates.size(); ++i) {
        ASSERT_EQ(harris[i], HarrisScore(pyramid[k], candidates[i].x, candidates[i].y)) << image.name << " " << k;
      }
      std::vector<OrbKeypoint> kps = SelectOrbLevelKeypoints(pyramid[k], k, corners, budgets[k]);
      ExpectDescribeEqualsGolden(pyramid[k], kps, image.name + " level " + std::to_string(k));
      OrientOrbKeypoints(pyramid[k], &kps);
      for (const auto& kp : kps) ++bins_seen[kp.angle_bin];
      if (k == 0) {
        std::cout << "[ info ] " << image.name << " level 0: " << candidates.size() << " Harris keypoints in "
                  << cycles << " modelled cycles\n";
      }
    }
  }
  // Real images exercise every ROM row.
  for (int b = 0; b < kOrbAngleBins; ++b) EXPECT_GT(bins_seen[b], 0) << "bin " << b;
}

// Every position modulo the 8-byte word, both borders, on noise.
TEST(OrbPatchAccelTest, EveryAlignmentAndBorderOnNoise) {
  const cv::Mat level = Noise(77, 61, 3);
  std::vector<OrbKeypoint> kps;
  std::vector<FastCorner> corners;
  for (int x = 18; x <= 77 - 19; ++x) {
    for (int y : {18, 30, 61 - 19}) {
      OrbKeypoint kp;
      kp.x = x;
      kp.y = y;
      kps.push_back(kp);
    }
  }
  for (int x = 4; x <= 77 - 5; ++x) corners.push_back({x, x % 2 ? 4 : 61 - 5, 0});
  ExpectDescribeEqualsGolden(level, kps, "noise");
  const auto harris = RunOrbHarrisOnImage(level, orb_frame::ToRecords(corners));
  for (size_t i = 0; i < corners.size(); ++i) ASSERT_EQ(harris[i], HarrisScore(level, corners[i].x, corners[i].y)) << i;
}

struct Bus {
  static constexpr uint32_t kBase = 0x20000000u;
  std::vector<uint8_t> bytes = std::vector<uint8_t>(1 << 18, 0xA5);
  OrbBusMemory memory() { return OrbBusMemory{bytes.data(), bytes.size(), kBase}; }
  uint8_t* at(uint32_t addr) { return bytes.data() + (addr - kBase); }
};

OrbPatchRegs PutPatchJob(Bus* bus, const cv::Mat& level, const std::vector<std::pair<int, int>>& xy, uint32_t mode) {
  OrbPatchRegs r;
  r.mode = mode;
  r.width = level.cols;
  r.height = level.rows;
  r.level_stride = r.blur_stride = 128;
  r.level_addr = Bus::kBase;
  r.blur_addr = Bus::kBase + 0x10000;
  const cv::Mat blurred = GaussianBlur7(level);
  for (int y = 0; y < level.rows; ++y) {
    std::memcpy(bus->at(r.level_addr) + 128 * y, level.ptr(y), level.cols);
    std::memcpy(bus->at(r.blur_addr) + 128 * y, blurred.ptr(y), level.cols);
  }
  r.kp_addr = Bus::kBase + 0x20000;
  for (size_t i = 0; i < xy.size(); ++i) {
    const uint32_t w = drivers::PackOrbCorner(xy[i].first, xy[i].second, 99);
    std::memcpy(bus->at(r.kp_addr) + 4 * i, &w, 4);
  }
  r.kp_count = static_cast<uint32_t>(xy.size());
  r.out_addr = Bus::kBase + 0x30000;
  return r;
}

TEST(OrbPatchAccelTest, KeypointsLeavingTheLevelGetZeroRecords) {
  const cv::Mat level = Noise(100, 80, 4);
  const std::vector<std::pair<int, int>> xy = {{50, 40}, {17, 40}, {50, 62}, {81, 61}, {3, 3}, {200, 10}, {60, 30}};
  for (uint32_t mode : {0u, 1u}) {
    Bus bus;
    const OrbPatchRegs r = PutPatchJob(&bus, level, xy, mode);
    const OrbPatchOutRegs out = RunOrbPatchCsim(bus.memory(), r);
    EXPECT_EQ(out.status, kOrbPatchStatusBadKeypoint) << mode;
    const size_t bytes = mode == 0 ? drivers::kOrbHarrisRecordBytes : drivers::kOrbDescribeRecordBytes;
    for (size_t i = 0; i < xy.size(); ++i) {
      const auto [x, y] = xy[i];
      const int reach = mode == 0 ? 4 : 18;
      const bool inside = x >= reach && y >= reach && x + reach < level.cols && y + reach < level.rows;
      const uint8_t* rec = bus.at(r.out_addr) + bytes * i;
      if (!inside) {
        for (size_t b = 0; b < bytes; ++b) ASSERT_EQ(rec[b], 0) << mode << " #" << i;
      } else if (mode == 0) {
        EXPECT_EQ(drivers::UnpackOrbHarrisRecord(rec), HarrisScore(level, x, y)) << i;
      } else {
        const drivers::OrbDescribeRecord d = drivers::UnpackOrbDescribeRecord(rec);
        EXPECT_EQ(d.m10, IntensityMoments(level, x, y).m10) << i;
      }
    }
    EXPECT_EQ(bus.at(r.out_addr)[bytes * xy.size()], 0xA5) << "nothing written past the records";
  }
}

TEST(OrbPatchAccelTest, BadParametersTouchNoMemory) {
  const cv::Mat level = Noise(100, 80, 5);
  struct Case {
    const char* what;
    void (*edit)(OrbPatchRegs*);
    uint32_t status;
  };
  const Case cases[] = {
      {"mode 2", [](OrbPatchRegs* r) { r->mode = 2; }, kOrbPatchStatusBadMode},
      {"width 0", [](OrbPatchRegs* r) { r->width = 0; }, kOrbPatchStatusBadSize},
      {"height 4096", [](OrbPatchRegs* r) { r->height = 4096; }, kOrbPatchStatusBadSize},
      {"stride below row", [](OrbPatchRegs* r) { r->level_stride = 96; }, kOrbPatchStatusBadSize},
      {"blur stride not x8", [](OrbPatchRegs* r) { r->blur_stride = 132; }, kOrbPatchStatusBadAlign},
      {"out misaligned", [](OrbPatchRegs* r) { r->out_addr += 4; }, kOrbPatchStatusBadAlign},
      {"records outside memory", [](OrbPatchRegs* r) { r->out_addr = Bus::kBase + (1u << 18) - 8; },
       kOrbPatchStatusAxiError},
      {"no keypoints", [](OrbPatchRegs* r) { r->kp_count = 0; }, 0u},
  };
  for (const Case& c : cases) {
    Bus bus;
    OrbPatchRegs r = PutPatchJob(&bus, level, {{50, 40}, {60, 30}}, 1);
    const std::vector<uint8_t> before = bus.bytes;
    c.edit(&r);
    EXPECT_EQ(RunOrbPatchCsim(bus.memory(), r).status, c.status) << c.what;
    EXPECT_TRUE(bus.bytes == before) << c.what;
  }
  // The blur stride does not matter in mode 0.
  Bus bus;
  OrbPatchRegs r = PutPatchJob(&bus, level, {{50, 40}}, 0);
  r.blur_stride = 3;
  EXPECT_EQ(RunOrbPatchCsim(bus.memory(), r).status, 0u);
}

}  // namespace
}  // namespace covis
