// The FAST driver and FastDetector on the twin of the PL (fast_accel + DMA + framer + DDR model): identical results
// to the golden model on real images, and every fault ends in a timeout or a reported error, a reset and an
// identical software result; engines made from one Accelerator share its platform and its fault state.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "drivers/fast/fast_driver.h"
#include "regs/fast_regs.h"
#include "sim/device/sim_platform.h"
#include "sw/accel/accelerator.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/fast/fast_accel_engine.h"
#include "sw/fast/fast_detector.h"
#include "tests/support/board_fakes.h"
#include "tests/support/register_override.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

using namespace std::chrono_literals;

accel::AccelOptions Sim() {
  accel::AccelOptions o;
  o.backend = accel::Backend::kSim;
  o.sim.twin.top = "fast";
  o.sim.twin.ddr.size_bytes = 16 << 20;
  o.timeout = 20ms;  // fabric time: a 1226x370 frame needs about 3 ms at 150 MHz
  o.log = false;
  return o;
}

std::unique_ptr<FastDetector> Detector(const std::shared_ptr<accel::Accelerator>& accelerator, int threshold) {
  FastDetectorOptions options;
  options.fast.threshold = threshold;
  return FastDetector::Create(options, accelerator);
}

cv::Mat Noise(int w, int h, unsigned seed) {
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() & 0xFF);
  return m;
}

std::vector<FastCorner> Golden(const cv::Mat& image, int threshold) { return DetectFast9(image, FastOptions{threshold}); }

// The twin FAST runs on: the one already open (also after a fault), else opened as the engines open it.
sim::SimPlatform& Twin(accel::Accelerator& accelerator) {
  std::string why;
  drivers::Platform* platform = accelerator.OpenedPlatform(FastKernelSite());
  if (!platform) platform = accelerator.PlatformFor(FastKernelSite(), &why);
  if (!platform) throw DeviceError("no FAST platform: " + why);
  return dynamic_cast<sim::SimPlatform&>(*platform);
}

TEST(FastDriver, RealImagesMatchTheGoldenModel) {
  std::vector<test::NamedImage> images;
  if (auto graf = FindDataFile("oxford-graf/graf1.png")) images.push_back({"graf1", *graf});
  for (const auto& k : test::KittiFrames(1)) images.push_back(k);
  COVIS_REQUIRE_DATA(images);
  const auto accelerator = accel::Accelerator::Create(Sim());
  for (const auto& named : images) {
    const cv::Mat image = test::LoadGrayOrEmpty(named.path);
    ASSERT_FALSE(image.empty()) << named.path;
    for (int t : {20, 40}) {
      const auto fast = Detector(accelerator, t);
      // The twin's own host-time counter: how long the simulation of the call took.
      const double wall_before = Twin(*accelerator).Counters()->wall_seconds;
      const auto got = fast->Detect(image);
      const double wall_seconds = Twin(*accelerator).Counters()->wall_seconds - wall_before;
      const AccelRunStats s = fast->last_run();
      ASSERT_EQ(s.backend, "sim") << fast->last_fallback_reason();
      EXPECT_EQ(got, Golden(image, t)) << named.name << " t=" << t;
      // At one pixel per clock the call cannot take fewer cycles than pixels.
      EXPECT_GE(s.fabric_cycles, static_cast<uint64_t>(image.total()));
      std::printf("%s %dx%d t=%d: %zu corners, %llu cycles = %.3f ms simulated fabric time at %.0f MHz "
                  "(transfers included); twin ran %.2f M cycles/s (host CPU time %.3f s)\n",
                  named.name.c_str(), image.cols, image.rows, t, got.size(),
                  static_cast<unsigned long long>(s.fabric_cycles), s.fabric_seconds() * 1e3, s.clock_hz / 1e6,
                  static_cast<double>(s.fabric_cycles) / wall_seconds / 1e6, wall_seconds);
    }
  }
}

TEST(FastDriver, SyntheticImagesMatchIncludingEdges) {
  const auto accelerator = accel::Accelerator::Create(Sim());
  for (int t : {0, 10, 60}) {
    const auto fast = Detector(accelerator, t);
    for (auto [w, h] : {std::pair{7, 7}, std::pair{64, 48}, std::pair{333, 17}}) {
      const cv::Mat image = Noise(w, h, static_cast<unsigned>(w * h));
      EXPECT_EQ(fast->Detect(image), Golden(image, t)) << w << "x" << h << " t=" << t;
      ASSERT_EQ(fast->last_run().backend, "sim") << fast->last_fallback_reason();
    }
  }
}

// The driver alone, in raw terms: records of a frame given as pixels and a stride, the cycles of the run.
TEST(FastDriver, TheDriverReturnsTheRecordsOfAFrame) {
  const auto accelerator = accel::Accelerator::Create(Sim());
  sim::SimPlatform& twin = Twin(*accelerator);
  drivers::FastDriver driver(twin, drivers::FastDriverOptions{});
  EXPECT_EQ(driver.max_width(), regs::fast::kMaxWidthDefault);
  const cv::Mat wide = Noise(120, 40, 11);
  const cv::Mat view = wide(cv::Rect(10, 0, 90, 40));  // rows 120 bytes apart
  const auto records = driver.Detect(view.data, view.step[0], 90, 40, 15);
  EXPECT_EQ(ToFastCorners(records), Golden(view, 15));
  EXPECT_GE(driver.last_run().cycles, 90u * 40u);
  EXPECT_EQ(driver.last_run().corners, records.size());
  EXPECT_THROW(driver.Detect(nullptr, 90, 90, 40, 15), InputError);
  EXPECT_THROW(driver.Detect(view.data, view.step[0], 0, 40, 15), InputError);
  // The threshold register takes what it is given; the IP refuses a threshold above 255 through STATUS.
  try {
    driver.Detect(view.data, view.step[0], 90, 40, 256);
    FAIL() << "threshold 256 accepted";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("bad threshold"), std::string::npos) << e.what();
  }
}

// Runs one fault: the first call must fall back with `reason_part` in the reason and identical corners.
void ExpectFallback(const std::function<void(sim::SimPlatform&)>& inject, const std::string& reason_part) {
  accel::AccelOptions options = Sim();
  options.timeout = 1ms;  // a 96x64 frame needs about 7,000 cycles = 0.05 ms
  options.on_fault = accel::OnFault::kFallBack;
  const auto accelerator = accel::Accelerator::Create(options);
  const auto fast = Detector(accelerator, 20);
  const cv::Mat image = Noise(96, 64, 7);
  ASSERT_EQ(fast->Detect(image), Golden(image, 20));
  ASSERT_EQ(fast->last_run().backend, "sim");
  inject(Twin(*accelerator));
  const auto got = fast->Detect(image);
  EXPECT_EQ(got, Golden(image, 20));
  EXPECT_EQ(fast->last_run().backend, "software");
  EXPECT_NE(fast->last_fallback_reason().find(reason_part), std::string::npos) << fast->last_fallback_reason();
  // Later calls stay in software, still identical, and so does another FAST engine of the same accelerator.
  EXPECT_EQ(fast->Detect(image), Golden(image, 20));
  EXPECT_EQ(fast->last_run().backend, "software");
  const auto other = Detector(accelerator, 30);
  EXPECT_EQ(other->Detect(image), Golden(image, 30));
  EXPECT_EQ(other->last_run().backend, "software");
}

TEST(FastDriver, MissingTlastTimesOutAndFallsBack) {
  ExpectFallback([](sim::SimPlatform& p) { p.twin().SetDropTlast(true); }, "did not complete within");
}

TEST(FastDriver, DdrThatStopsAnsweringTimesOutAndFallsBack) {
  ExpectFallback([](sim::SimPlatform& p) { p.twin().ddr().faults().hang_reads = true; }, "did not complete within");
}

TEST(FastDriver, SlaveErrorIsReportedWithTheAddressAndFallsBack) {
  ExpectFallback(
      [](sim::SimPlatform& p) {
        p.twin().ddr().faults().slverr_begin = p.dma_region().bus_base;
        p.twin().ddr().faults().slverr_end = p.dma_region().bus_base + p.dma_region().size;
      },
      "DMASlvErr");
}

TEST(FastDriver, CorruptRecordsAreADecodeErrorWithTheAddress) {
  ExpectFallback([](sim::SimPlatform& p) { p.twin().ddr().faults().write_xor = 0x0000'0F00'0000'0F00ull; }, " at 0x1");
}

TEST(FastDriver, TooLargeForTheLengthRegisterIsRefusedBeforeHardware) {
  accel::AccelOptions o = Sim();
  o.sim.twin.dma_length_bits = 14;  // the driver's DMA options follow the twin's
  o.on_fault = accel::OnFault::kFallBack;
  const auto accelerator = accel::Accelerator::Create(o);
  const auto fast = Detector(accelerator, 20);
  const cv::Mat small = Noise(96, 64, 3);  // 6144 bytes
  ASSERT_EQ(fast->Detect(small), Golden(small, 20));
  ASSERT_EQ(fast->last_run().backend, "sim") << fast->last_fallback_reason();
  const uint64_t cycles = Twin(*accelerator).Counters()->cycles;
  const cv::Mat image = Noise(200, 100, 3);  // 20000 bytes > 16383
  EXPECT_EQ(fast->Detect(image), Golden(image, 20));
  EXPECT_EQ(fast->last_run().backend, "software");
  EXPECT_NE(fast->last_fallback_reason().find("14-bit length register"), std::string::npos)
      << fast->last_fallback_reason();
  // Nothing ran on the fabric for the refused call except the reset that follows a fault.
  EXPECT_LE(Twin(*accelerator).Counters()->cycles - cycles, 16u);
}

TEST(FastDriver, WiderThanTheIpIsRefusedBeforeHardware) {
  accel::AccelOptions o = Sim();
  const cv::Mat image = Noise(2100, 9, 5);
  EXPECT_THROW(Detector(accel::Accelerator::Create(o), 20)->Detect(image), DeviceError);  // sim means the IP
  o.on_fault = accel::OnFault::kFallBack;
  const auto fast = Detector(accel::Accelerator::Create(o), 20);
  EXPECT_EQ(fast->Detect(image), Golden(image, 20));
  EXPECT_EQ(fast->last_run().backend, "software");
  EXPECT_NE(fast->last_fallback_reason().find("MAX_WIDTH"), std::string::npos) << fast->last_fallback_reason();
}

// A platform whose fast_accel answers another ID or version: the driver must refuse it (tests/support/register_override.h).
test::RegisterOverridePlatform Overriding(const sim::SimOptions& o, uint32_t offset, uint32_t value) {
  return test::RegisterOverridePlatform(o, "fast_accel", offset, value);
}

TEST(FastDriver, IdOrVersionMismatchIsRefused) {
  const sim::SimOptions o = Sim().sim;
  {
    auto p = Overriding(o, regs::fast::kId, 0x4D415443);
    EXPECT_THROW(drivers::FastDriver(p, drivers::FastDriverOptions{}), DeviceError);
  }
  {
    auto p = Overriding(o, regs::fast::kVersion, 0x0002'0000);
    try {
      drivers::FastDriver driver(p, drivers::FastDriverOptions{});
      FAIL();
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("major 2"), std::string::npos) << e.what();
    }
  }
  {
    auto p = Overriding(o, regs::fast::kVersion, regs::fast::kVersionValue + 1);  // a newer minor is fine
    EXPECT_NO_THROW(drivers::FastDriver(p, drivers::FastDriverOptions{}));
  }
}

// ---- What a board has that the twin has not (tests/support/board_fakes.h) ----

using test::UioInterrupt;
using test::WrappingPlatform;

// The Vitis export of fast_accel has no ID, VERSION or MAX_WIDTH register.
WrappingPlatform::Wrap AsVitisExport(std::vector<std::string> compatible, std::map<std::string, uint32_t> properties) {
  return test::AsVitisExport("fast_accel", {regs::fast::kId, regs::fast::kVersion, regs::fast::kMaxWidth},
                             std::move(compatible), std::move(properties));
}

const std::vector<std::string> kFastNode{"covis,fast-accel-1", "generic-uio"};

TEST(FastDriver, BoardTwinSlotsCarryTheOverlaysCompatibles) {
  sim::SimPlatform twin(Sim().sim);
  std::map<std::string, std::vector<std::string>> compatible;
  for (const auto& info : twin.List()) compatible[info.name] = info.compatible;
  EXPECT_EQ(compatible["fast_accel"], (std::vector<std::string>{drivers::FastAccelCompatible(), "generic-uio"}));
  EXPECT_EQ(compatible["fast_dma"], (std::vector<std::string>{drivers::kAxiDmaCompatible, "generic-uio"}));
  EXPECT_EQ(compatible["fast_framer"], (std::vector<std::string>{drivers::kVideoFramerCompatible, "generic-uio"}));
  drivers::FastDriver driver(twin, drivers::FastDriverOptions{});
  EXPECT_TRUE(driver.identity().by_registers);
  EXPECT_TRUE(driver.identity().by_device_tree);
}

// The block design instantiates the Vitis exports; their register maps have no ID, VERSION or MAX_WIDTH, so the
// driver identifies fast_accel by the overlay's compatible and takes MAX_WIDTH from its covis,max-width cell.
TEST(FastDriver, BoardVitisExportWithoutIdRegistersIsIdentifiedByItsNode) {
  const sim::SimOptions o = Sim().sim;
  const cv::Mat image = Noise(90, 40, 12);
  {
    WrappingPlatform p(o, AsVitisExport(kFastNode, {{"covis,max-width", 2048}}));
    drivers::FastDriver driver(p, drivers::FastDriverOptions{});
    EXPECT_EQ(driver.version(), 0u);
    EXPECT_TRUE(driver.identity().by_device_tree);
    EXPECT_FALSE(driver.identity().by_registers);
    EXPECT_EQ(driver.max_width(), 2048u);
    EXPECT_EQ(ToFastCorners(driver.Detect(image.data, image.step[0], 90, 40, 15)), Golden(image, 15));
  }
  {
    // The node's width is the limit: a wider frame is refused before any register is touched.
    WrappingPlatform p(o, AsVitisExport(kFastNode, {{"covis,max-width", 64}}));
    drivers::FastDriver driver(p, drivers::FastDriverOptions{});
    try {
      driver.Detect(image.data, image.step[0], 90, 40, 15);
      FAIL() << "a frame wider than the node's max width was accepted";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("MAX_WIDTH 64"), std::string::npos) << e.what();
    }
  }
  {
    WrappingPlatform p(o, AsVitisExport(kFastNode, {}));
    try {
      drivers::FastDriver driver(p, drivers::FastDriverOptions{});
      FAIL() << "no MAX_WIDTH from anywhere";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("\"covis,max-width\""), std::string::npos) << e.what();
    }
  }
  {
    WrappingPlatform p(o, AsVitisExport({"generic-uio"}, {{"covis,max-width", 2048}}));
    try {
      drivers::FastDriver driver(p, drivers::FastDriverOptions{});
      FAIL() << "an IP without ID registers under a node that does not name it";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("does not name the IP"), std::string::npos) << e.what();
    }
  }
  {
    WrappingPlatform p(o, AsVitisExport({"covis,match-accel-2", "generic-uio"}, {{"covis,max-width", 2048}}));
    EXPECT_THROW(drivers::FastDriver(p, drivers::FastDriverOptions{}), DeviceError);
  }
}

TEST(FastDriver, BoardInterruptsLeftPendingAreClearedAtStartAndBySoftReset) {
  std::vector<UioInterrupt*> lines;
  WrappingPlatform p(Sim().sim, test::WithLeftInterrupts({"fast_accel", "fast_dma"}, &lines));
  const cv::Mat image = Noise(64, 48, 21);
  drivers::FastDriver driver(p, drivers::FastDriverOptions{});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(ToFastCorners(driver.Detect(image.data, image.step[0], 64, 48, 20)), Golden(image, 20));
  EXPECT_EQ(ToFastCorners(driver.Detect(image.data, image.step[0], 64, 48, 25)), Golden(image, 25));
  for (auto* line : lines) line->Left();
  driver.SoftReset();
  EXPECT_EQ(ToFastCorners(driver.Detect(image.data, image.step[0], 64, 48, 20)), Golden(image, 20));
  // Without the soft reset, a stale DMA event ends the wait before the transfer did: refused, not misread.
  for (auto* line : lines) line->Left();
  try {
    driver.Detect(image.data, image.step[0], 64, 48, 20);
    FAIL() << "a stale interrupt was taken for the end of the transfer";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("interrupt without S2MM completion"), std::string::npos) << e.what();
  }
}

// The IP's interrupt line carries done only (IER), so a wake whose ISR lacks the done bit is not the end of the
// run: its STATUS and CORNER_COUNT may be another run's.
TEST(FastDriver, BoardInterruptWithoutTheDoneBitIsRefused) {
  auto p = Overriding(Sim().sim, regs::fast::kIsr, 0);
  drivers::FastDriver driver(p, drivers::FastDriverOptions{});
  const cv::Mat image = Noise(64, 48, 22);
  try {
    driver.Detect(image.data, image.step[0], 64, 48, 20);
    FAIL() << "a wake without done was taken for the end of the run";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("interrupt without the done bit (ISR 0x00000000"), std::string::npos) << e.what();
  }
}

TEST(FastDriver, TheTwinWithoutTheAcceleratorIsADeviceErrorUnlessSetToFallBack) {
  accel::AccelOptions o = Sim();
  o.sim.twin.top = "loopback";
  EXPECT_THROW(Detector(accel::Accelerator::Create(o), 20)->Detect(Noise(40, 30, 1)), DeviceError);
  o.on_fault = accel::OnFault::kFallBack;
  const auto fast = Detector(accel::Accelerator::Create(o), 20);
  const cv::Mat image = Noise(40, 30, 1);
  EXPECT_EQ(fast->Detect(image), Golden(image, 20));
  EXPECT_EQ(fast->last_run().backend, "software");
  EXPECT_NE(fast->last_fallback_reason().find("fast_accel"), std::string::npos) << fast->last_fallback_reason();
}

TEST(FastDriver, BadImagesAreInputErrorsOnEveryBackend) {
  const auto accelerator = accel::Accelerator::Create(Sim());
  const auto fast = Detector(accelerator, 20);
  EXPECT_THROW(fast->Detect(cv::Mat()), InputError);
  EXPECT_THROW(fast->Detect(cv::Mat(10, 10, CV_8UC3)), InputError);
  EXPECT_THROW(Detector(accelerator, 300), InputError);
  EXPECT_EQ(fast->Detect(Noise(30, 30, 2)), Golden(Noise(30, 30, 2), 20));
  EXPECT_EQ(fast->last_run().backend, "sim");
}

// One Accelerator, two FAST engines: one twin (one DMA memory) between them, and a fault of one is a fault of both.
TEST(FastDriver, EnginesFromOneAcceleratorShareOnePlatformAndOneFaultState) {
  accel::AccelOptions o = Sim();
  o.timeout = 1ms;
  o.on_fault = accel::OnFault::kFallBack;
  const auto accelerator = accel::Accelerator::Create(o);
  const auto a = Detector(accelerator, 20);
  const auto b = Detector(accelerator, 40);
  const cv::Mat image = Noise(96, 64, 9);
  EXPECT_EQ(a->Detect(image), Golden(image, 20));
  drivers::Platform* after_a = accelerator->OpenedPlatform(FastKernelSite());
  ASSERT_NE(after_a, nullptr);
  const uint64_t cycles_after_a = after_a->Counters()->cycles;
  EXPECT_EQ(b->Detect(image), Golden(image, 40));
  EXPECT_EQ(a->last_run().backend, "sim");
  EXPECT_EQ(b->last_run().backend, "sim");
  EXPECT_EQ(accelerator->OpenedPlatform(FastKernelSite()), after_a);
  // b's frame ran on the same twin: its clock moved on by b's run.
  EXPECT_GE(after_a->Counters()->cycles - cycles_after_a, b->last_run().fabric_cycles);
  EXPECT_GE(b->last_run().fabric_cycles, static_cast<uint64_t>(image.total()));

  Twin(*accelerator).twin().SetDropTlast(true);
  EXPECT_EQ(a->Detect(image), Golden(image, 20));
  EXPECT_EQ(a->last_run().backend, "software");
  EXPECT_TRUE(accelerator->Faulted("FAST"));
  EXPECT_EQ(accelerator->FaultCount("FAST"), 1);
  // b never saw the fault itself, yet does not use the faulted IP again.
  EXPECT_EQ(b->Detect(image), Golden(image, 40));
  EXPECT_EQ(b->last_run().backend, "software");
  EXPECT_EQ(accelerator->FaultCount("FAST"), 1);
}

// Under sim (as under board) a fault is the caller's error, after the PL reset; the next call runs on the fabric.
TEST(FastDriver, AFaultUnderSimIsADeviceErrorAfterThePlReset) {
  accel::AccelOptions o = Sim();
  o.timeout = 1ms;
  const auto accelerator = accel::Accelerator::Create(o);
  const auto fast = Detector(accelerator, 20);
  const cv::Mat image = Noise(96, 64, 9);
  EXPECT_EQ(fast->Detect(image), Golden(image, 20));
  Twin(*accelerator).twin().SetDropTlast(true);
  try {
    fast->Detect(image);
    FAIL() << "no DeviceError";
  } catch (const DeviceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("FAST accelerator failed: "), std::string::npos) << what;
    EXPECT_NE(what.find("PL reset (sim)"), std::string::npos) << what;
    EXPECT_NE(what.find("--accel sim does not fall back"), std::string::npos) << what;
  }
  EXPECT_EQ(accelerator->FaultCount("FAST"), 1);
}

// With retries allowed, each fault is survived by the reset and one call in software; the fabric answers again
// until the last allowed fault, and the record of the calls says so.
TEST(FastDriver, RetriesAfterTheResetUpToMaxFaults) {
  accel::AccelOptions o = Sim();
  o.timeout = 1ms;
  o.on_fault = accel::OnFault::kFallBack;
  o.max_faults = 3;
  const auto accelerator = accel::Accelerator::Create(o);
  const auto fast = Detector(accelerator, 20);
  const cv::Mat image = Noise(96, 64, 9);
  for (int fault = 1; fault <= 3; ++fault) {
    EXPECT_EQ(fast->Detect(image), Golden(image, 20));
    EXPECT_EQ(fast->last_run().backend, "sim");
    Twin(*accelerator).twin().SetDropTlast(true);
    EXPECT_EQ(fast->Detect(image), Golden(image, 20));
    EXPECT_EQ(fast->last_run().backend, "software");
    Twin(*accelerator).twin().SetDropTlast(false);
    EXPECT_EQ(accelerator->FaultCount("FAST"), fault);
  }
  EXPECT_TRUE(accelerator->GaveUp("FAST"));
  EXPECT_EQ(fast->Detect(image), Golden(image, 20));
  EXPECT_EQ(fast->last_run().backend, "software");
  const std::vector<accel::KernelUse> uses = accelerator->Uses();
  ASSERT_EQ(uses.size(), 1u);
  EXPECT_EQ(uses[0].fabric_calls, 3);
  EXPECT_EQ(uses[0].software_calls, 4);
  EXPECT_EQ(uses[0].Ran(), "sim+software");
  EXPECT_NE(uses[0].Describe().find("FAST: sim for 3 calls, software for 4 calls; fell back after 3 faults, then "
                                    "software for good (last: "),
            std::string::npos)
      << uses[0].Describe();
}

// The first call's log line counts the cycles of its frame alone (the driver is opened before), so it says what
// last_run() says.
TEST(FastDriver, TheLogLineStatesTheCyclesOfTheCall) {
  accel::AccelOptions o = Sim();
  o.log = true;
  const auto fast = Detector(accel::Accelerator::Create(o), 20);
  const cv::Mat image = Noise(96, 64, 5);
  testing::internal::CaptureStderr();
  EXPECT_EQ(fast->Detect(image), Golden(image, 20));
  const std::string log = testing::internal::GetCapturedStderr();
  const AccelRunStats run = fast->last_run();
  ASSERT_EQ(run.backend, "sim");
  EXPECT_NE(log.find("covis: FAST ran on the sim accelerator (twin: " + std::to_string(run.fabric_cycles) +
                     " cycles = "),
            std::string::npos)
      << log;
}

}  // namespace
}  // namespace covis
