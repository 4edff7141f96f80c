// orb_level_accel (hls/orb) as C-simulation against the golden phases: DetectOrbLevelCorners (no mask),
// GaussianBlur7 and ResizeLinearExact, on every level of real images and on synthetic edge cases; the register-level
// behaviour (status bits, capacity, untouched memory) through RunOrbLevelCsim on a bus memory.
#include "hls/orb/orb_level_accel.h"

#include <cstring>
#include <random>

#include <gtest/gtest.h>

#include "sim/orb/orb_csim.h"
#include "sw/core/data_dir.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/linear_exact_resize.h"
#include "sw/orb/orb_accel_engine.h"
#include "sw/orb/orb_frame_plan.h"
#include "sw/orb/orb_pyramid.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

using sim::OrbBusMemory;
using sim::OrbLevelCsimOutput;
using sim::OrbLevelOutRegs;
using sim::OrbLevelRegs;
using sim::RunOrbLevelCsim;
using sim::RunOrbLevelOnImage;

std::vector<test::NamedImage> Images(std::initializer_list<const char*> names) {
  std::vector<test::NamedImage> out;
  for (const auto& image : test::AllRealImages())
    for (const char* name : names)
      if (image.name == name) out.push_back(image);
  return out;
}

cv::Mat Noise(int w, int h, uint32_t seed) {
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() >> 24);
  return m;
}

// Blocks of two grey values with noise: plateaus and strong corners, so NMS ties and many corners occur.
cv::Mat Blocks(int w, int h, uint32_t seed) {
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      m.at<uint8_t>(y, x) = static_cast<uint8_t>(((x / 5 + y / 3) & 1) ? 40 + (rng() & 15) : 200 - (rng() & 15));
  return m;
}

void ExpectLevelEqualsGolden(const cv::Mat& level, int threshold, int edge, cv::Size next_size,
                             const std::string& what) {
  OrbOptions options;
  options.fast_threshold = threshold;
  std::vector<uint32_t> coefs;
  if (next_size.width > 0) {
    // Any size pair, not only the pyramid's: the axis words the way MakeOrbFramePlan builds them.
    const LinearExactAxis ax = MakeLinearExactAxis(level.cols, next_size.width);
    const LinearExactAxis ay = MakeLinearExactAxis(level.rows, next_size.height);
    for (int d = 0; d < next_size.width; ++d) coefs.push_back(drivers::PackOrbResizeCoef(ax.index0[d], ax.weight1[d]));
    for (int d = 0; d < next_size.height; ++d) coefs.push_back(drivers::PackOrbResizeCoef(ay.index0[d], ay.weight1[d]));
  }
  const OrbLevelCsimOutput out = RunOrbLevelOnImage(level, threshold, edge, next_size, coefs);
  const std::vector<FastCorner> corners = orb_frame::ToFastCorners(out.corners);
  // Corners: cv::FAST's, then the edge filter (DetectOrbLevelCorners applies edge_threshold >= 18 only, so filter
  // DetectFast9 here for any edge).
  std::vector<FastCorner> golden;
  for (const FastCorner& c : DetectFast9(level, FastOptions{threshold})) {
    if (c.x >= edge && c.x + edge < level.cols && c.y >= edge && c.y + edge < level.rows) golden.push_back(c);
  }
  ASSERT_EQ(corners.size(), golden.size()) << what;
  EXPECT_EQ(out.corner_count, golden.size()) << what;
  for (size_t i = 0; i < golden.size(); ++i) ASSERT_EQ(corners[i], golden[i]) << what << " corner " << i;
  ASSERT_EQ(cv::countNonZero(out.blurred != GaussianBlur7(level)), 0) << what << " blur";
  if (next_size.width > 0) {
    ASSERT_EQ(cv::countNonZero(out.next != ResizeLinearExact(level, next_size)), 0) << what << " resize";
  }
  EXPECT_GE(out.cycles, static_cast<uint32_t>(level.total())) << what;
}

// Every level of the pyramid, chained through the kernel's own resize output (as the accelerator runs it).
TEST(OrbLevelAccelTest, ChainedLevelsEqualGoldenOnRealImages) {
  const auto images = Images({"graf1", "kitti07/000000", "rgbd/1", "box"});
  COVIS_REQUIRE_DATA(images);
  OrbOptions options;
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    const OrbFramePlan plan = MakeOrbFramePlan(gray.size(), options);
    const auto pyramid = BuildOrbPyramid(gray, options);
    cv::Mat level = gray;
    for (int k = 0; k < options.nlevels; ++k) {
      const OrbLevelPlan& lp = plan.levels[k];
      const OrbLevelCsimOutput out = RunOrbLevelOnImage(level, options.fast_threshold, options.edge_threshold,
                                                        lp.next_size, orb_frame::CoefWords(lp.resize_taps));
      const auto golden = DetectOrbLevelCorners(pyramid[k], cv::Mat(), options);
      ASSERT_EQ(orb_frame::ToFastCorners(out.corners), golden) << image.name << " level " << k;
      ASSERT_EQ(cv::countNonZero(out.blurred != GaussianBlur7(pyramid[k])), 0) << image.name << " level " << k;
      if (k == 0) {
        std::cout << "[ info ] " << image.name << " level 0: " << out.corner_count << " corners, " << out.cycles
                  << " kernel loop iterations for " << level.total() << " pixels\n";
      }
      if (k + 1 < options.nlevels) {
        ASSERT_EQ(cv::countNonZero(out.next != pyramid[k + 1]), 0) << image.name << " level " << k + 1;
        level = out.next;
      }
    }
  }
}

TEST(OrbLevelAccelTest, SyntheticSizesThresholdsAndEdges) {
  ExpectLevelEqualsGolden(Noise(7, 7, 1), 0, 0, {6, 6}, "7x7 noise t=0 edge 0");
  ExpectLevelEqualsGolden(Noise(13, 9, 2), 10, 3, {11, 8}, "13x9");
  ExpectLevelEqualsGolden(Blocks(333, 97, 3), 7, 31, {278, 81}, "blocks 333x97");
  ExpectLevelEqualsGolden(Blocks(101, 64, 4), 0, 4, {84, 53}, "blocks t=0 edge 4");
  ExpectLevelEqualsGolden(Noise(640, 48, 5), 20, 31, {533, 40}, "noise 640x48");
  ExpectLevelEqualsGolden(Noise(161, 70, 6), 255, 31, cv::Size(), "t=255, no resize");
  ExpectLevelEqualsGolden(Blocks(static_cast<int>(kOrbLevelMaxWidth), 12, 7), 30, 3, {1707, 10}, "max width");
  ExpectLevelEqualsGolden(Noise(50, 50, 8), 20, 31, {42, 42}, "edge wider than half the level");
}

// A bus memory with canary bytes, for the register-level tests.
struct Bus {
  std::vector<uint8_t> bytes = std::vector<uint8_t>(1 << 20, 0xA5);
  OrbBusMemory memory() { return OrbBusMemory{bytes.data(), bytes.size(), 0x40000000u}; }
  static constexpr uint32_t kBase = 0x40000000u;
  uint8_t* at(uint32_t addr) { return bytes.data() + (addr - kBase); }
  size_t Changed() const {
    size_t n = 0;
    for (uint8_t b : bytes) n += b != 0xA5;
    return n;
  }
};

OrbLevelRegs PutLevel(Bus* bus, const cv::Mat& level, uint32_t stride) {
  OrbLevelRegs r;
  r.src_addr = Bus::kBase + 0x1000;
  r.src_stride = stride;
  r.width = level.cols;
  r.height = level.rows;
  for (int y = 0; y < level.rows; ++y) std::memcpy(bus->at(r.src_addr) + y * stride, level.ptr(y), level.cols);
  r.blur_addr = Bus::kBase + 0x40000;
  r.blur_stride = stride;
  r.corner_addr = Bus::kBase + 0x80000;
  r.corner_capacity = 1000;
  return r;
}

TEST(OrbLevelAccelTest, StridesPaddingAndCapacity) {
  const cv::Mat level = Blocks(90, 70, 11);
  Bus bus;
  OrbLevelRegs r = PutLevel(&bus, level, 128);  // stride well beyond the row
  r.edge = 3;
  r.threshold = 10;
  std::vector<FastCorner> golden;
  for (const FastCorner& c : DetectFast9(level, FastOptions{10}))
    if (c.x >= 3 && c.x + 3 < level.cols && c.y >= 3 && c.y + 3 < level.rows) golden.push_back(c);
  ASSERT_GT(golden.size(), 20u);
  r.corner_capacity = 7;  // odd, below the count
  const OrbLevelOutRegs out = RunOrbLevelCsim(bus.memory(), r);
  EXPECT_EQ(out.status, kOrbLevelStatusOverflow);
  EXPECT_EQ(out.corner_count, golden.size());
  for (uint32_t i = 0; i < 7; ++i) {
    uint32_t word;
    std::memcpy(&word, bus.at(r.corner_addr) + 4 * i, 4);
    EXPECT_EQ(orb_frame::ToFastCorners({drivers::UnpackOrbCorner(word)})[0], golden[i]) << i;
  }
  uint32_t after;
  std::memcpy(&after, bus.at(r.corner_addr) + 28, 4);
  EXPECT_EQ(after, 0u);  // the odd last record's pair partner is written as zero (whole 64-bit words)
  EXPECT_EQ(bus.at(r.corner_addr)[32], 0xA5);  // nothing past the capacity's words
  const cv::Mat blur = GaussianBlur7(level);
  for (int y = 0; y < level.rows; ++y) {
    ASSERT_EQ(0, std::memcmp(bus.at(r.blur_addr) + y * 128, blur.ptr(y), level.cols)) << y;
    // Row padding: the last word's tail is zero, the rest of the stride untouched.
    for (int x = level.cols; x < 96; ++x) ASSERT_EQ(bus.at(r.blur_addr)[y * 128 + x], 0) << y;
    for (int x = 96; x < 128; ++x) ASSERT_EQ(bus.at(r.blur_addr)[y * 128 + x], 0xA5) << y;
  }
}

TEST(OrbLevelAccelTest, BadParametersTouchNoMemory) {
  const cv::Mat level = Noise(64, 64, 12);
  struct Case {
    const char* what;
    void (*edit)(OrbLevelRegs*);
    uint32_t status;
  };
  const Case cases[] = {
      {"width 6", [](OrbLevelRegs* r) { r->width = 6; }, kOrbLevelStatusBadSize},
      {"too wide", [](OrbLevelRegs* r) { r->width = kOrbLevelMaxWidth + 1; r->src_stride = r->blur_stride = 4096; },
       kOrbLevelStatusBadSize},
      {"threshold 256", [](OrbLevelRegs* r) { r->threshold = 256; }, kOrbLevelStatusBadSize},
      {"stride below row", [](OrbLevelRegs* r) { r->src_stride = 56; }, kOrbLevelStatusBadSize},
      {"stride not x8", [](OrbLevelRegs* r) { r->blur_stride = 68; }, kOrbLevelStatusBadAlign},
      {"src misaligned", [](OrbLevelRegs* r) { r->src_addr += 4; }, kOrbLevelStatusBadAlign},
      {"next wider", [](OrbLevelRegs* r) { r->next_width = 65; r->next_height = 10; r->next_stride = 72; },
       kOrbLevelStatusBadSize},
      {"outside memory", [](OrbLevelRegs* r) { r->blur_addr = Bus::kBase + (1u << 20) - 64; }, kOrbLevelStatusAxiError},
  };
  for (const Case& c : cases) {
    Bus bus;
    OrbLevelRegs r = PutLevel(&bus, level, 64);
    const size_t before = bus.Changed();
    c.edit(&r);
    const OrbLevelOutRegs out = RunOrbLevelCsim(bus.memory(), r);
    EXPECT_EQ(out.status, c.status) << c.what;
    EXPECT_EQ(out.corner_count, 0u) << c.what;
    EXPECT_EQ(bus.Changed(), before) << c.what;
  }
}

TEST(OrbLevelAccelTest, BadCoefficientTablesAreRefused) {
  const cv::Mat level = Noise(64, 64, 13);
  const LinearExactAxis ax = MakeLinearExactAxis(64, 53);
  std::vector<uint32_t> good;
  for (int d = 0; d < 53; ++d) good.push_back(drivers::PackOrbResizeCoef(ax.index0[d], ax.weight1[d]));
  for (int d = 0; d < 53; ++d) good.push_back(drivers::PackOrbResizeCoef(ax.index0[d], ax.weight1[d]));
  struct Case {
    const char* what;
    size_t index;
    uint32_t word;
  };
  const Case cases[] = {
      {"weight 257", 3, drivers::PackOrbResizeCoef(ax.index0[3], 257)},
      {"index past the source", 52, drivers::PackOrbResizeCoef(63, 10)},
      {"not increasing", 10, good[9]},
      {"row not increasing", 53 + 20, good[53 + 19]},
  };
  for (const Case& c : cases) {
    Bus bus;
    OrbLevelRegs r = PutLevel(&bus, level, 64);
    r.next_width = 53;
    r.next_height = 53;
    r.next_stride = 56;
    r.next_addr = Bus::kBase + 0xC0000;
    r.coef_addr = Bus::kBase + 0xE0000;
    std::vector<uint32_t> words = good;
    words[c.index] = c.word;
    std::memcpy(bus.at(r.coef_addr), words.data(), 4 * words.size());
    const size_t before = bus.Changed();
    EXPECT_EQ(RunOrbLevelCsim(bus.memory(), r).status, kOrbLevelStatusBadSize) << c.what;
    EXPECT_EQ(bus.Changed(), before) << c.what;
    // The good table on the same bus runs clean.
    std::memcpy(bus.at(r.coef_addr), good.data(), 4 * good.size());
    EXPECT_EQ(RunOrbLevelCsim(bus.memory(), r).status, 0u) << c.what;
  }
}

}  // namespace
}  // namespace covis
