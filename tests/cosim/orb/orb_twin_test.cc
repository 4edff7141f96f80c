// The ORB driver and covis::Orb's accelerated engine on the twin of the PL (orb_level_accel + orb_patch_accel + the
// HP arbiter + the DDR model): bit-identical to the golden model on real images with and without random DDR stalls,
// every fault ends in a timeout or a reported error, a reset and an identical software result, and covis::Orb's
// sim backend runs it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "drivers/orb/orb_driver.h"
#include "regs/orb_level_regs.h"
#include "regs/orb_patch_regs.h"
#include "sim/device/sim_platform.h"
#include "sim/pl/pl_twin.h"
#include "sw/accel/accelerator.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/cosim/orb_cosim.h"
#include "sw/orb/orb.h"
#include "sw/orb/orb_accel_engine.h"
#include "tests/support/register_override.h"
#include "tests/support/test_data.h"

namespace covis::drivers {
namespace {

using namespace std::chrono_literals;

bool TwinHasOrb() {
  const auto tops = sim::AvailableTwinTops();
  return std::find(tops.begin(), tops.end(), OrbKernelSite().twin_top) != tops.end();
}

#define REQUIRE_ORB_TWIN() \
  if (!TwinHasOrb()) GTEST_SKIP() << "this build's PL twin has no 'orb' top"

cv::Mat Texture(int w, int h, unsigned seed) {
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int v = 128 + static_cast<int>(60 * std::sin(x * 0.13 + seed) * std::cos(y * 0.09)) +
                    static_cast<int>(rng() % 50) - 25;
      m.at<uint8_t>(y, x) = static_cast<uint8_t>(std::clamp(v, 0, 255));
    }
  }
  return m;
}

OrbOptions Options(int n) {
  OrbOptions o;
  o.nfeatures = n;
  o.accel.backend = accel::Backend::kOff;
  return o;
}

accel::AccelOptions Sim(std::chrono::microseconds timeout = 100ms) {
  accel::AccelOptions a = cosim::OrbCosimAccelOptions(0.0, 1);
  a.timeout = timeout;
  return a;
}

// covis::Orb's accelerated engine on an accelerator of its own.
std::unique_ptr<OrbAccelEngine> Engine(const OrbOptions& options, const accel::AccelOptions& accel) {
  return std::make_unique<OrbAccelEngine>(options, accel::Accelerator::Create(accel));
}

sim::SimPlatform& Twin(OrbAccelEngine& orb) { return dynamic_cast<sim::SimPlatform&>(*orb.platform()); }

TEST(OrbTwin, RealImagesAreBitIdenticalToTheGoldenModel) {
  REQUIRE_ORB_TWIN();
  std::vector<test::NamedImage> images;
  if (auto p = FindDataFile("rgbd-pair/1.png")) images.push_back({"rgbd/1", *p});
  for (const auto& k : test::KittiFrames(1)) images.push_back(k);
  COVIS_REQUIRE_DATA(images);
  const auto orb = Engine(Options(1000), Sim());
  for (const auto& named : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(named.path);
    ASSERT_FALSE(gray.empty()) << named.path;
    const cosim::OrbCheck c = cosim::CheckOrbOnImage(gray, orb.get());
    EXPECT_TRUE(c.rtl_equal) << named.name << ": " << c.mismatch;
    EXPECT_TRUE(c.hls_equal) << named.name << ": " << c.mismatch;
    // Level 0 alone streams one pixel per clock at best.
    EXPECT_GE(c.run.cycles, static_cast<uint64_t>(gray.total()));
    EXPECT_GE(c.ddr_bytes_read, static_cast<uint64_t>(gray.total()));
    std::printf("%s %dx%d: %zu keypoints, %llu cycles = %.3f ms simulated fabric time at 150 MHz, DDR %.2f MB read "
                "%.2f MB written; twin %.2f s wall (%.2f M cycles/s)\n",
                named.name.c_str(), gray.cols, gray.rows, c.golden_keypoints,
                static_cast<unsigned long long>(c.run.cycles), c.run.fabric_seconds() * 1e3,
                static_cast<double>(c.ddr_bytes_read) / 1e6, static_cast<double>(c.ddr_bytes_written) / 1e6,
                c.run.wall_seconds, static_cast<double>(c.run.cycles) / c.run.wall_seconds / 1e6);
    for (size_t k = 0; k < c.run.levels.size(); ++k) {
      const OrbLevelRun& l = c.run.levels[k];
      std::printf("  level %zu %dx%d: stream %llu, harris %llu (%zu candidates), describe %llu (%zu keypoints)\n", k,
                  l.size.width, l.size.height, static_cast<unsigned long long>(l.stream_cycles),
                  static_cast<unsigned long long>(l.harris_cycles), l.candidates,
                  static_cast<unsigned long long>(l.describe_cycles), l.keypoints);
    }
  }
}

TEST(OrbTwin, RandomDdrStallsChangeTimingNotResults) {
  REQUIRE_ORB_TWIN();
  const cv::Mat gray = Texture(320, 240, 4);
  const OrbFeatures golden = ExtractOrbGolden(gray, cv::Mat(), Options(500));
  const auto clean = Engine(Options(500), Sim());
  ASSERT_EQ(cosim::OrbFeaturesDiff(clean->Extract(gray, cv::Mat()), golden), "");
  ASSERT_EQ(clean->fallback().last_backend(), "sim") << clean->fallback().last_reason();
  const uint64_t clean_cycles = clean->last_frame().cycles;
  for (uint64_t seed : {1u, 7u}) {
    const auto stalled = Engine(Options(500), cosim::OrbCosimAccelOptions(0.3, seed));
    EXPECT_EQ(cosim::OrbFeaturesDiff(stalled->Extract(gray, cv::Mat()), golden), "") << "seed " << seed;
    ASSERT_EQ(stalled->fallback().last_backend(), "sim") << stalled->fallback().last_reason();
    // The stalls happened, and moved the timing (which way depends on how the two IPs' bursts then interleave).
    uint64_t stalled_cycles = 0;
    for (int channel = 0; channel < 5; ++channel) stalled_cycles += Twin(*stalled).twin().ddr().stall_cycles(channel);
    EXPECT_GT(stalled_cycles, 0u) << "seed " << seed;
    EXPECT_NE(stalled->last_frame().cycles, clean_cycles) << "seed " << seed;
    std::printf("320x240, seed %llu: %llu cycles with stalls (%llu stalled channel-cycles), %llu without\n",
                static_cast<unsigned long long>(seed), static_cast<unsigned long long>(stalled->last_frame().cycles),
                static_cast<unsigned long long>(stalled_cycles), static_cast<unsigned long long>(clean_cycles));
  }
}

TEST(OrbTwin, PhasesAreReportedPerLevel) {
  REQUIRE_ORB_TWIN();
  const auto orb = Engine(Options(500), Sim());
  const cv::Mat gray = Texture(400, 300, 2);
  ASSERT_EQ(cosim::OrbFeaturesDiff(orb->Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(500))), "");
  const AccelRunStats s = orb->LastRun();
  EXPECT_EQ(s.backend, "sim");
  EXPECT_DOUBLE_EQ(s.clock_hz, 150e6);
  ASSERT_EQ(s.phases.size(), 3 * orb->last_frame().levels.size());
  EXPECT_EQ(s.phases[0].first, "level0.stream");
  EXPECT_EQ(s.fabric_cycles, orb->fallback().last_cycles());  // the frame is the whole call on the fabric
  uint64_t stream_sum = 0;
  for (const auto& l : orb->last_frame().levels) {
    stream_sum += l.stream_cycles;
    EXPECT_GE(l.stream_cycles, static_cast<uint64_t>(l.size.area()));
  }
  // The level passes run one after the other; the patch passes overlap them, so the frame is at least their sum.
  EXPECT_GE(s.fabric_cycles, stream_sum);
}

// One fault after a clean frame: the next call must fall back with `reason_part` in the reason, give identical
// features, and stay in software.
accel::AccelOptions FallingBack(accel::AccelOptions o, int max_faults = 1) {
  o.on_fault = accel::OnFault::kFallBack;
  o.max_faults = max_faults;
  return o;
}

void ExpectFallback(const std::function<void(sim::SimPlatform&)>& inject, const std::string& reason_part) {
  // A 160x120 frame needs well under 0.5 ms of fabric time.
  const auto orb = Engine(Options(200), FallingBack(Sim(2ms)));
  const cv::Mat gray = Texture(160, 120, 5);
  const OrbFeatures golden = ExtractOrbGolden(gray, cv::Mat(), Options(200));
  ASSERT_EQ(cosim::OrbFeaturesDiff(orb->Extract(gray, cv::Mat()), golden), "");
  ASSERT_EQ(orb->fallback().last_backend(), "sim") << orb->fallback().last_reason();
  inject(Twin(*orb));
  EXPECT_EQ(cosim::OrbFeaturesDiff(orb->Extract(gray, cv::Mat()), golden), "");
  EXPECT_EQ(orb->fallback().last_backend(), "software");
  EXPECT_NE(orb->fallback().last_reason().find(reason_part), std::string::npos) << orb->fallback().last_reason();
  EXPECT_EQ(cosim::OrbFeaturesDiff(orb->Extract(gray, cv::Mat()), golden), "");
  EXPECT_EQ(orb->fallback().last_backend(), "software");
}

TEST(OrbTwin, DdrThatStopsAnsweringTimesOutAndFallsBack) {
  REQUIRE_ORB_TWIN();
  ExpectFallback([](sim::SimPlatform& p) { p.twin().ddr().faults().hang_reads = true; }, "did not complete within 2");
}

TEST(OrbTwin, SlaveErrorIsReportedWithTheAddressAndFallsBack) {
  REQUIRE_ORB_TWIN();
  ExpectFallback(
      [](sim::SimPlatform& p) {
        p.twin().ddr().faults().slverr_begin = p.dma_region().bus_base;
        p.twin().ddr().faults().slverr_end = p.dma_region().bus_base + p.dma_region().size;
      },
      "axi_error");
}

// With retries allowed, the frame after a survived fault runs on the reset twin again, with a driver opened anew.
TEST(OrbTwin, AfterASurvivedFaultTheNextFrameRunsOnTheResetTwin) {
  REQUIRE_ORB_TWIN();
  const auto orb = Engine(Options(200), FallingBack(Sim(2ms), 2));
  const cv::Mat gray = Texture(160, 120, 5);
  const OrbFeatures golden = ExtractOrbGolden(gray, cv::Mat(), Options(200));
  Twin(*orb).twin().ddr().faults().hang_reads = true;
  EXPECT_EQ(cosim::OrbFeaturesDiff(orb->Extract(gray, cv::Mat()), golden), "");
  EXPECT_EQ(orb->fallback().last_backend(), "software");
  Twin(*orb).twin().ddr().faults().hang_reads = false;
  EXPECT_EQ(cosim::OrbFeaturesDiff(orb->Extract(gray, cv::Mat()), golden), "");
  EXPECT_EQ(orb->fallback().last_backend(), "sim") << orb->fallback().last_reason();
  EXPECT_EQ(orb->fallback().faults(), 1);
}

TEST(OrbTwin, SimOnATwinWithoutTheOrbIpsIsADeviceError) {
  accel::AccelOptions o = Sim();
  o.sim.twin.top = "loopback";
  const auto orb = Engine(Options(100), o);
  EXPECT_THROW(orb->Extract(Texture(160, 120, 1), cv::Mat()), DeviceError);
}

TEST(OrbTwin, UnmappedRegisterIsADecodeErrorWithTheAddress) {
  REQUIRE_ORB_TWIN();
  sim::SimPlatform platform(Sim().sim);
  auto dev = platform.Open("orb_level_accel");
  try {
    // Past the register map but inside the 64 KiB window: the IP answers SLVERR.
    dev->Read32(0xFFFC);
    FAIL() << "expected DeviceError";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("0x4000fffc"), std::string::npos) << e.what();
  }
}

TEST(OrbTwin, TheTwinWithoutTheOrbIpsFallsBackWhenSetTo) {
  accel::AccelOptions o = FallingBack(Sim());
  o.sim.twin.top = "loopback";
  const auto orb = Engine(Options(100), o);
  EXPECT_FALSE(orb->accelerated());
  const cv::Mat gray = Texture(160, 120, 1);
  EXPECT_EQ(cosim::OrbFeaturesDiff(orb->Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(100))), "");
  EXPECT_EQ(orb->fallback().last_backend(), "software");
  EXPECT_NE(orb->fallback().last_reason().find("orb_level_accel"), std::string::npos) << orb->fallback().last_reason();
}

// A twin whose orb_patch_accel answers another ID or version: the driver must refuse it (tests/support/register_override.h).
test::RegisterOverridePlatform Overriding(const sim::SimOptions& o, uint32_t offset, uint32_t value) {
  return test::RegisterOverridePlatform(o, "orb_patch_accel", offset, value);
}

TEST(OrbTwin, IdOrVersionMismatchIsRefused) {
  REQUIRE_ORB_TWIN();
  const sim::SimOptions o = Sim().sim;
  {
    auto p = Overriding(o, regs::orb_patch::kId, regs::orb_level::kIdValue);
    try {
      OrbDriver d(p, OrbDriverOptions{});
      FAIL();
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("ID register reads 0x4f52424c"), std::string::npos) << e.what();
    }
  }
  {
    auto p = Overriding(o, regs::orb_patch::kVersion, 0x0003'0000);
    EXPECT_THROW(OrbDriver(p, OrbDriverOptions{}), DeviceError);
  }
  {
    // The fallback path: the engine on a refusing platform runs in software from the start.
    OrbAccelEngine orb(Options(100), accel::Accelerator::OnPlatform(
                                         std::make_unique<test::RegisterOverridePlatform>(
                                             o, "orb_patch_accel", regs::orb_patch::kId, 0x1234'5678),
                                         Sim()));
    EXPECT_FALSE(orb.accelerated());
    const cv::Mat gray = Texture(160, 120, 3);
    EXPECT_EQ(cosim::OrbFeaturesDiff(orb.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(100))),
              "");
    EXPECT_NE(orb.fallback().last_reason().find("ID register reads 0x12345678"), std::string::npos)
        << orb.fallback().last_reason();
  }
  sim::SimPlatform real(o);
  OrbDriver d(real, OrbDriverOptions{});
  EXPECT_EQ(d.level_version() >> 16, regs::orb_level::kVersionMajor);
  EXPECT_EQ(d.patch_version() >> 16, regs::orb_patch::kVersionMajor);
}

TEST(OrbTwin, CovisOrbSimBackendRunsTheTwin) {
  REQUIRE_ORB_TWIN();
  const cv::Mat gray = Texture(320, 240, 8);
  OrbOptions o = Options(300);
  o.accel = Sim();
  cv::Ptr<Orb> sim = Orb::create(o);
  o.accel.backend = accel::Backend::kOff;
  cv::Ptr<Orb> sw = Orb::create(o);
  std::vector<cv::KeyPoint> k1, k2;
  cv::Mat d1, d2;
  sim->detectAndCompute(gray, cv::noArray(), k1, d1);
  sw->detectAndCompute(gray, cv::noArray(), k2, d2);
  EXPECT_EQ(sim->backendName(), "sim");
  ASSERT_EQ(k1.size(), k2.size());
  for (size_t i = 0; i < k1.size(); ++i) {
    EXPECT_EQ(k1[i].pt, k2[i].pt);
    EXPECT_EQ(k1[i].angle, k2[i].angle);
    EXPECT_EQ(k1[i].response, k2[i].response);
    EXPECT_EQ(k1[i].octave, k2[i].octave);
  }
  EXPECT_EQ(cv::norm(d1, d2, cv::NORM_HAMMING), 0.0);
  const AccelRunStats run = sim->last_run();
  EXPECT_EQ(run.backend, "sim");
  EXPECT_GT(run.fabric_cycles, static_cast<uint64_t>(gray.total()));
  EXPECT_EQ(sw->last_run().backend, "software");
}

// Two engines made from one accelerator share its twin and its fault state: a fault of one sends both to
// software, and the twin is the same platform for both.
TEST(OrbTwin, EnginesOfOneAcceleratorShareTheTwinAndTheFaultState) {
  REQUIRE_ORB_TWIN();
  accel::AccelOptions options = Sim(2ms);
  options.on_fault = accel::OnFault::kFallBack;
  const auto accelerator = accel::Accelerator::Create(options);
  OrbAccelEngine a(Options(200), accelerator), b(Options(100), accelerator);
  ASSERT_NE(a.platform(), nullptr);
  EXPECT_EQ(a.platform(), b.platform());
  EXPECT_EQ(accelerator->OpenedPlatform(OrbKernelSite()), a.platform());
  const cv::Mat gray = Texture(160, 120, 6);
  EXPECT_EQ(cosim::OrbFeaturesDiff(a.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(200))), "");
  EXPECT_EQ(cosim::OrbFeaturesDiff(b.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(100))), "");
  ASSERT_EQ(a.fallback().last_backend(), "sim");
  ASSERT_EQ(b.fallback().last_backend(), "sim");
  Twin(a).twin().ddr().faults().hang_reads = true;
  EXPECT_EQ(cosim::OrbFeaturesDiff(a.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(200))), "");
  EXPECT_EQ(a.fallback().last_backend(), "software");
  Twin(a).twin().ddr().faults().hang_reads = false;
  EXPECT_EQ(cosim::OrbFeaturesDiff(b.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(100))), "");
  EXPECT_EQ(b.fallback().last_backend(), "software");
  EXPECT_EQ(b.fallback().software_reason(), "accelerator failed");
  EXPECT_EQ(accelerator->FaultCount(OrbKernelSite().kernel), 1);
}

}  // namespace
}  // namespace covis::drivers
