// The FAST driver on the twin of the PL (fast_accel + DMA + framer + DDR model): identical results to the golden
// model on real images, and every fault ends in a timeout or a reported error, a reset and an identical software
// result.
#include <gtest/gtest.h>

#include <random>

#include "drivers/fast/accelerated_fast.h"
#include "drivers/fast/fast_driver.h"
#include "regs/fast_regs.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "tests/support/register_override.h"
#include "tests/support/test_data.h"

namespace covis::drivers {
namespace {

using namespace std::chrono_literals;

AccelOptions Sim() {
  AccelOptions o;
  o.backend = AccelBackend::kSim;
  o.sim.twin.top = "fast";
  o.sim.twin.ddr.size_bytes = 16 << 20;
  o.timeout = 20ms;  // fabric time: a 1226x370 frame needs about 3 ms at 150 MHz
  o.log = false;
  return o;
}

cv::Mat Noise(int w, int h, unsigned seed) {
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() & 0xFF);
  return m;
}

SimPlatform& Twin(AcceleratedFast& fast) { return dynamic_cast<SimPlatform&>(*fast.platform()); }

TEST(FastDriver, RealImagesMatchTheGoldenModel) {
  std::vector<test::NamedImage> images;
  if (auto graf = FindDataFile("oxford-graf/graf1.png")) images.push_back({"graf1", *graf});
  for (const auto& k : test::KittiFrames(1)) images.push_back(k);
  COVIS_REQUIRE_DATA(images);
  AcceleratedFast fast(Sim());
  for (const auto& named : images) {
    const cv::Mat image = test::LoadGrayOrEmpty(named.path);
    ASSERT_FALSE(image.empty()) << named.path;
    for (int t : {20, 40}) {
      const auto expected = DetectFast9(image, FastOptions{t});
      const auto got = fast.Detect(image, FastOptions{t});
      ASSERT_EQ(fast.last_backend(), "sim") << fast.last_fallback_reason();
      EXPECT_EQ(got, expected) << named.name << " t=" << t;
      const FastRunStats s = fast.last_run();
      // At one pixel per clock the call cannot take fewer cycles than pixels.
      EXPECT_GE(s.cycles, static_cast<uint64_t>(image.total()));
      std::printf("%s %dx%d t=%d: %zu corners, %llu cycles = %.3f ms simulated fabric time at %.0f MHz "
                  "(transfers included); twin ran %.2f M cycles/s (host CPU time %.3f s)\n",
                  named.name.c_str(), image.cols, image.rows, t, got.size(), static_cast<unsigned long long>(s.cycles),
                  static_cast<double>(s.cycles) / s.clock_hz * 1e3, s.clock_hz / 1e6,
                  static_cast<double>(s.cycles) / s.wall_seconds / 1e6, s.wall_seconds);
    }
  }
}

TEST(FastDriver, SyntheticImagesMatchIncludingEdges) {
  AcceleratedFast fast(Sim());
  for (auto [w, h] : {std::pair{7, 7}, std::pair{64, 48}, std::pair{333, 17}}) {
    const cv::Mat image = Noise(w, h, static_cast<unsigned>(w * h));
    for (int t : {0, 10, 60}) {
      EXPECT_EQ(fast.Detect(image, FastOptions{t}), DetectFast9(image, FastOptions{t})) << w << "x" << h << " t=" << t;
      ASSERT_EQ(fast.last_backend(), "sim") << fast.last_fallback_reason();
    }
  }
}

// Runs one fault: the first call must fall back with `reason_part` in the reason and identical corners.
void ExpectFallback(const std::function<void(SimPlatform&)>& inject, const std::string& reason_part) {
  AccelOptions options = Sim();
  options.timeout = 1ms;  // a 96x64 frame needs about 7,000 cycles = 0.05 ms
  AcceleratedFast fast(options);
  const cv::Mat image = Noise(96, 64, 7);
  ASSERT_EQ(fast.Detect(image, FastOptions{20}), DetectFast9(image, FastOptions{20}));
  ASSERT_EQ(fast.last_backend(), "sim");
  inject(Twin(fast));
  const auto got = fast.Detect(image, FastOptions{20});
  EXPECT_EQ(got, DetectFast9(image, FastOptions{20}));
  EXPECT_EQ(fast.last_backend(), "software");
  EXPECT_NE(fast.last_fallback_reason().find(reason_part), std::string::npos) << fast.last_fallback_reason();
  // Later calls stay in software, still identical.
  EXPECT_EQ(fast.Detect(image, FastOptions{30}), DetectFast9(image, FastOptions{30}));
  EXPECT_EQ(fast.last_backend(), "software");
}

TEST(FastDriver, MissingTlastTimesOutAndFallsBack) {
  ExpectFallback([](SimPlatform& p) { p.twin().SetDropTlast(true); }, "did not complete within");
}

TEST(FastDriver, DdrThatStopsAnsweringTimesOutAndFallsBack) {
  ExpectFallback([](SimPlatform& p) { p.twin().ddr().faults().hang_reads = true; }, "did not complete within");
}

TEST(FastDriver, SlaveErrorIsReportedWithTheAddressAndFallsBack) {
  ExpectFallback(
      [](SimPlatform& p) {
        p.twin().ddr().faults().slverr_begin = p.dma_region().bus_base;
        p.twin().ddr().faults().slverr_end = p.dma_region().bus_base + p.dma_region().size;
      },
      "DMASlvErr");
}

TEST(FastDriver, CorruptRecordsAreADecodeErrorWithTheAddress) {
  ExpectFallback([](SimPlatform& p) { p.twin().ddr().faults().write_xor = 0x0000'0F00'0000'0F00ull; }, " at 0x1");
}

TEST(FastDriver, TooLargeForTheLengthRegisterIsRefusedBeforeHardware) {
  AccelOptions o = Sim();
  o.sim.twin.dma_length_bits = 14;
  FastDriverOptions d;
  d.dma.length_bits = 14;
  AcceleratedFast fast(o, d);
  const uint64_t cycles = Twin(fast).Counters()->cycles;
  const cv::Mat image = Noise(200, 100, 3);  // 20000 bytes > 16383
  EXPECT_EQ(fast.Detect(image, FastOptions{20}), DetectFast9(image, FastOptions{20}));
  EXPECT_EQ(fast.last_backend(), "software");
  EXPECT_NE(fast.last_fallback_reason().find("14-bit length register"), std::string::npos) << fast.last_fallback_reason();
  // Nothing ran on the fabric for the refused call except the reset that follows a fault.
  EXPECT_LE(Twin(fast).Counters()->cycles - cycles, 16u);
}

TEST(FastDriver, WiderThanTheIpIsRefusedBeforeHardware) {
  AcceleratedFast fast(Sim());
  const cv::Mat image = Noise(2100, 9, 5);
  EXPECT_EQ(fast.Detect(image, FastOptions{20}), DetectFast9(image, FastOptions{20}));
  EXPECT_EQ(fast.last_backend(), "software");
  EXPECT_NE(fast.last_fallback_reason().find("MAX_WIDTH"), std::string::npos) << fast.last_fallback_reason();
}

// A platform whose fast_accel answers another ID or version: the driver must refuse it (tests/support/register_override.h).
test::RegisterOverridePlatform Overriding(const SimOptions& o, uint32_t offset, uint32_t value) {
  return test::RegisterOverridePlatform(o, "fast_accel", offset, value);
}

TEST(FastDriver, IdOrVersionMismatchIsRefused) {
  const SimOptions o = Sim().sim;
  {
    auto p = Overriding(o, regs::fast::kId, 0x4D415443);
    EXPECT_THROW(FastDriver(p, FastDriverOptions{}), DeviceError);
  }
  {
    auto p = Overriding(o, regs::fast::kVersion, 0x0002'0000);
    try {
      FastDriver driver(p, FastDriverOptions{});
      FAIL();
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("major 2"), std::string::npos) << e.what();
    }
  }
  {
    auto p = Overriding(o, regs::fast::kVersion, regs::fast::kVersionValue + 1);  // a newer minor is fine
    EXPECT_NO_THROW(FastDriver(p, FastDriverOptions{}));
  }
}

TEST(FastDriver, TheTwinWithoutTheAcceleratorFallsBack) {
  AccelOptions o = Sim();
  o.sim.twin.top = "loopback";
  AcceleratedFast fast(o);
  const cv::Mat image = Noise(40, 30, 1);
  EXPECT_EQ(fast.Detect(image, FastOptions{20}), DetectFast9(image, FastOptions{20}));
  EXPECT_EQ(fast.last_backend(), "software");
}

TEST(FastDriver, BadImagesAreInputErrorsOnEveryBackend) {
  AcceleratedFast fast(Sim());
  EXPECT_THROW(fast.Detect(cv::Mat(), FastOptions{20}), InputError);
  EXPECT_THROW(fast.Detect(cv::Mat(10, 10, CV_8UC3), FastOptions{20}), InputError);
  EXPECT_THROW(fast.Detect(Noise(10, 10, 1), FastOptions{300}), InputError);
  EXPECT_EQ(fast.Detect(Noise(30, 30, 2), FastOptions{20}).size(), DetectFast9(Noise(30, 30, 2), FastOptions{20}).size());
  EXPECT_EQ(fast.last_backend(), "sim");
}

}  // namespace
}  // namespace covis::drivers
