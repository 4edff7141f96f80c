// The ORB driver and the frame schedule (sw/orb/orb_accel_engine.h) against the fake platform (both IPs as C++
// models of the contract's memory formats, no Verilator): bit-identical to ExtractOrbGolden on real and synthetic
// images, buffers reused across frames, every fault a DeviceError naming the device (and the engine's fallback
// identical), limits refused before any run.
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>

#include "drivers/orb/orb_driver.h"
#include "regs/orb_level_regs.h"
#include "regs/orb_patch_regs.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/orb/orb_accel_engine.h"
#include "tests/support/test_data.h"
#include "tests/unit/orb_driver/fake_orb_platform.h"
#include "tests/unit/orb_driver/orb_features_equal.h"

namespace covis::drivers {
namespace {

using test::FakeOrbPlatform;
using test::ReferenceOrbKernels;

cv::Mat Noise(int w, int h, unsigned seed) {
  // Smooth blobs plus noise: enough corners at every level, unlike white noise.
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const int v = 128 + static_cast<int>(60 * std::sin(x * 0.11 + seed) * std::cos(y * 0.07)) + static_cast<int>(rng() % 50) - 25;
      m.at<uint8_t>(y, x) = static_cast<uint8_t>(std::clamp(v, 0, 255));
    }
  }
  return m;
}

OrbOptions Options(int nfeatures, int nlevels = 8) {
  OrbOptions o;
  o.nfeatures = nfeatures;
  o.nlevels = nlevels;
  o.accel.backend = accel::Backend::kOff;
  return o;
}

accel::AccelOptions Quiet() {
  accel::AccelOptions a;
  a.log = false;
  a.timeout = std::chrono::milliseconds(5);
  return a;
}

// One frame through the schedule on `driver`.
OrbFeatures Extract(OrbDriver& driver, const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options,
                    OrbRunStats* stats = nullptr) {
  return RunOrbFrame(driver, gray, mask, options, stats);
}

// covis::Orb's accelerated engine on a fake platform of its own.
struct FakeEngine {
  FakeOrbPlatform* platform;
  std::unique_ptr<OrbAccelEngine> engine;
};
FakeEngine MakeEngine(const OrbOptions& options, test::FakeOrbKernels kernels, size_t ddr_bytes = 32u << 20,
                      bool with_patch = true) {
  auto owned = std::make_unique<FakeOrbPlatform>(std::move(kernels), ddr_bytes, with_patch);
  FakeOrbPlatform* platform = owned.get();
  auto accelerator = accel::Accelerator::OnPlatform(std::move(owned), Quiet());
  return FakeEngine{platform, std::make_unique<OrbAccelEngine>(options, std::move(accelerator))};
}

TEST(OrbDriver, RealImagesAreBitIdenticalToTheGoldenModel) {
  std::vector<test::NamedImage> images;
  for (const char* f : {"oxford-graf/graf1.png", "opencv-box/box_in_scene.png", "rgbd-pair/1.png"}) {
    if (auto p = FindDataFile(f)) images.push_back({f, *p});
  }
  for (const auto& k : test::KittiFrames(1)) images.push_back(k);
  COVIS_REQUIRE_DATA(images);
  FakeOrbPlatform platform(ReferenceOrbKernels());
  OrbDriver driver(platform, OrbDriverOptions{});
  for (const auto& named : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(named.path);
    ASSERT_FALSE(gray.empty()) << named.path;
    for (int n : {500, 1000}) {
      const OrbFeatures expected = ExtractOrbGolden(gray, cv::Mat(), Options(n));
      OrbRunStats s;
      const OrbFeatures got = Extract(driver, gray, cv::Mat(), Options(n), &s);
      EXPECT_TRUE(test::OrbFeaturesEqual(got, expected)) << named.name << " n=" << n;
      EXPECT_GT(got.keypoints.size(), 100u) << named.name;
      ASSERT_FALSE(s.levels.empty());
      EXPECT_GT(s.levels[0].corners, s.levels[0].keypoints);
      EXPECT_GT(s.levels[0].stream_cycles, 0u);
      EXPECT_GT(s.levels[0].describe_cycles, 0u);
    }
  }
}

TEST(OrbDriver, MasksLevelCountsAndThresholdsMatch) {
  FakeOrbPlatform platform(ReferenceOrbKernels());
  OrbDriver driver(platform, OrbDriverOptions{});
  const cv::Mat gray = Noise(320, 240, 3);
  cv::Mat mask(gray.size(), CV_8UC1, cv::Scalar(0));
  mask(cv::Rect(40, 30, 200, 150)).setTo(255);
  for (int levels : {1, 3, 8}) {
    for (int t : {10, 20, 40}) {
      OrbOptions o = Options(300, levels);
      o.fast_threshold = t;
      EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, gray, cv::Mat(), o), ExtractOrbGolden(gray, cv::Mat(), o)))
          << levels << " levels, t " << t;
      EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, gray, mask, o), ExtractOrbGolden(gray, mask, o)))
          << levels << " levels, t " << t << ", masked";
    }
  }
  OrbOptions o = Options(200);
  o.edge_threshold = 18;
  EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, gray, cv::Mat(), o), ExtractOrbGolden(gray, cv::Mat(), o)));
}

TEST(OrbDriver, TinyImagesWithoutDetectingLevelsGiveNothingLikeTheGoldenModel) {
  FakeOrbPlatform platform(ReferenceOrbKernels());
  OrbDriver driver(platform, OrbDriverOptions{});
  for (auto [w, h] : {std::pair{60, 60}, std::pair{63, 200}, std::pair{70, 70}, std::pair{100, 64}}) {
    const cv::Mat gray = Noise(w, h, 9);
    const OrbOptions o = Options(100, 2);
    EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, gray, cv::Mat(), o), ExtractOrbGolden(gray, cv::Mat(), o)))
        << w << "x" << h;
  }
}

TEST(OrbDriver, BuffersAreAllocatedOncePerImageSize) {
  FakeOrbPlatform platform(ReferenceOrbKernels());
  {
    OrbDriver driver(platform, OrbDriverOptions{});
    const cv::Mat a = Noise(320, 240, 1), b = Noise(320, 240, 2), c = Noise(200, 150, 3);
    Extract(driver, a, cv::Mat(), Options(500));
    const size_t in_use = platform.buffers_in_use();
    EXPECT_GT(in_use, 0u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, i % 2 ? a : b, cv::Mat(), Options(500)),
                                         ExtractOrbGolden(i % 2 ? a : b, cv::Mat(), Options(500))));
      EXPECT_EQ(platform.buffers_in_use(), in_use);
    }
    EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, c, cv::Mat(), Options(500)), ExtractOrbGolden(c, cv::Mat(), Options(500))));
    EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, a, cv::Mat(), Options(500)), ExtractOrbGolden(a, cv::Mat(), Options(500))));
  }
  EXPECT_EQ(platform.buffers_in_use(), 0u);  // nothing leaks when the driver goes
}

TEST(OrbDriver, BadInputIsAnInputErrorBeforeAnyRun) {
  FakeOrbPlatform platform(ReferenceOrbKernels());
  OrbDriver driver(platform, OrbDriverOptions{});
  EXPECT_THROW(Extract(driver, cv::Mat(), cv::Mat(), Options(100)), InputError);
  EXPECT_THROW(Extract(driver, cv::Mat(100, 100, CV_8UC3), cv::Mat(), Options(100)), InputError);
  EXPECT_THROW(Extract(driver, Noise(100, 100, 1), cv::Mat(50, 50, CV_8UC1), Options(100)), InputError);
  // Too small for 8 levels: level 7 of a 1x1 image would be 0x0 (the golden model refuses it the same way).
  EXPECT_THROW(ExtractOrbGolden(cv::Mat(1, 1, CV_8UC1, cv::Scalar(9)), cv::Mat(), Options(100, 8)), InputError);
  EXPECT_THROW(Extract(driver, cv::Mat(1, 1, CV_8UC1, cv::Scalar(9)), cv::Mat(), Options(100, 8)), InputError);
  EXPECT_EQ(platform.runs("orb_level_accel"), 0);
}

TEST(OrbDriver, ImagesBeyondTheIpLimitsAreRefusedBeforeAnyRun) {
  FakeOrbPlatform platform(ReferenceOrbKernels(), 64u << 20);
  OrbDriver driver(platform, OrbDriverOptions{});
  try {
    Extract(driver, Noise(2100, 100, 1), cv::Mat(), Options(100, 2));
    FAIL() << "expected DeviceError";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("MAX_WIDTH 2048"), std::string::npos) << e.what();
  }
  EXPECT_EQ(platform.runs("orb_level_accel"), 0);
}

TEST(OrbDriver, DmaRegionTooSmallIsRefusedBeforeAnyRun) {
  FakeOrbPlatform platform(ReferenceOrbKernels(), 256u << 10);
  OrbDriver driver(platform, OrbDriverOptions{});
  EXPECT_THROW(Extract(driver, Noise(640, 480, 1), cv::Mat(), Options(100)), DeviceError);
  EXPECT_EQ(platform.runs("orb_level_accel"), 0);
}

TEST(OrbDriver, IdentityIsChecked) {
  {
    FakeOrbPlatform p(ReferenceOrbKernels());
    p.faults("orb_level_accel").read_override[regs::orb_level::kId] = 0x46415354;
    try {
      OrbDriver d(p, OrbDriverOptions{});
      FAIL();
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("orb_level_accel at 0x40000000: ID register reads 0x46415354"),
                std::string::npos) << e.what();
    }
  }
  {
    FakeOrbPlatform p(ReferenceOrbKernels());
    p.faults("orb_patch_accel").read_override[regs::orb_patch::kVersion] = 0x0002'0000;
    try {
      OrbDriver d(p, OrbDriverOptions{});
      FAIL();
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("has major 2"), std::string::npos) << e.what();
    }
  }
  {
    FakeOrbPlatform p(ReferenceOrbKernels());
    p.faults("orb_patch_accel").read_override[regs::orb_patch::kVersion] = regs::orb_patch::kVersionValue + 0x100;
    EXPECT_NO_THROW(OrbDriver(p, OrbDriverOptions{}));  // a newer minor version is fine
  }
  {
    FakeOrbPlatform p(ReferenceOrbKernels(), 8u << 20, /*with_patch=*/false);
    try {
      OrbDriver d(p, OrbDriverOptions{});
      FAIL();
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("no device 'orb_patch_accel'"), std::string::npos) << e.what();
    }
  }
}

// ---- What a board has that the fake's defaults have not ----

// The Vitis exports of orb_level_accel and orb_patch_accel have the hand RTL's register maps without ID, VERSION,
// MAX_WIDTH and MAX_HEIGHT (unmapped words read 0): the driver identifies them by the overlay's compatibles and
// takes the limits from the node's cells.
void AsVitisExport(FakeOrbPlatform& p, std::map<std::string, uint32_t> level_properties) {
  for (uint32_t offset : {regs::orb_level::kId, regs::orb_level::kVersion, regs::orb_level::kMaxWidth,
                          regs::orb_level::kMaxHeight}) {
    p.faults("orb_level_accel").read_override[offset] = 0;
  }
  for (uint32_t offset : {regs::orb_patch::kId, regs::orb_patch::kVersion}) {
    p.faults("orb_patch_accel").read_override[offset] = 0;
  }
  p.node("orb_level_accel").properties = std::move(level_properties);
}

TEST(OrbDriver, BoardNodesCarryTheOverlaysCompatibles) {
  FakeOrbPlatform p(ReferenceOrbKernels());
  OrbDriver driver(p, OrbDriverOptions{});
  EXPECT_EQ(p.node("orb_level_accel").compatible[0], "covis,orb-level-accel-1");
  EXPECT_EQ(p.node("orb_patch_accel").compatible[0], "covis,orb-patch-accel-1");
  EXPECT_TRUE(driver.level_identity().by_registers);
  EXPECT_TRUE(driver.level_identity().by_device_tree);
  EXPECT_TRUE(driver.patch_identity().by_registers);
  EXPECT_TRUE(driver.patch_identity().by_device_tree);
}

TEST(OrbDriver, BoardVitisExportWithoutIdRegistersIsIdentifiedByItsNode) {
  const cv::Mat gray = Noise(320, 240, 9);
  {
    FakeOrbPlatform p(ReferenceOrbKernels());
    AsVitisExport(p, {{"covis,max-width", 2048}, {"covis,max-height", 2048}});
    OrbDriver driver(p, OrbDriverOptions{});
    EXPECT_EQ(driver.level_version(), 0u);
    EXPECT_EQ(driver.patch_version(), 0u);
    EXPECT_TRUE(driver.level_identity().by_device_tree);
    EXPECT_FALSE(driver.level_identity().by_registers);
    EXPECT_FALSE(driver.patch_identity().by_registers);
    EXPECT_EQ(driver.max_width(), 2048u);
    EXPECT_EQ(driver.max_height(), 2048u);
    EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, gray, cv::Mat(), Options(300)),
                                       ExtractOrbGolden(gray, cv::Mat(), Options(300))));
  }
  {
    // The node's limits are the limits.
    FakeOrbPlatform p(ReferenceOrbKernels());
    AsVitisExport(p, {{"covis,max-width", 256}, {"covis,max-height", 2048}});
    OrbDriver driver(p, OrbDriverOptions{});
    try {
      driver.CheckImageSize(320, 240);
      FAIL() << "an image wider than the node's max width was accepted";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("MAX_WIDTH 256"), std::string::npos) << e.what();
    }
  }
  {
    FakeOrbPlatform p(ReferenceOrbKernels());
    AsVitisExport(p, {{"covis,max-width", 2048}});
    try {
      OrbDriver driver(p, OrbDriverOptions{});
      FAIL() << "no MAX_HEIGHT from anywhere";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("\"covis,max-height\""), std::string::npos) << e.what();
    }
  }
  {
    FakeOrbPlatform p(ReferenceOrbKernels());
    AsVitisExport(p, {{"covis,max-width", 2048}, {"covis,max-height", 2048}});
    p.node("orb_patch_accel").compatible = {"generic-uio"};
    try {
      OrbDriver driver(p, OrbDriverOptions{});
      FAIL() << "an IP without ID registers under a node that does not name it";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("orb_patch_accel at 0x40010000"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("does not name the IP"), std::string::npos) << e.what();
    }
  }
  {
    // The two slots swapped in the overlay: each node names the other IP.
    FakeOrbPlatform p(ReferenceOrbKernels());
    p.node("orb_level_accel").compatible = {"covis,orb-patch-accel-1", "generic-uio"};
    EXPECT_THROW(OrbDriver(p, OrbDriverOptions{}), DeviceError);
  }
}

TEST(OrbDriver, BoardInterruptsLeftPendingAreClearedAtStartAndBySoftReset) {
  const cv::Mat gray = Noise(320, 240, 10);
  const OrbFeatures expected = ExtractOrbGolden(gray, cv::Mat(), Options(300));
  FakeOrbPlatform p(ReferenceOrbKernels());
  p.LeaveInterruptPending("orb_level_accel");
  p.LeaveInterruptPending("orb_patch_accel");
  OrbDriver driver(p, OrbDriverOptions{});
  EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, gray, cv::Mat(), Options(300)), expected));
  EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, gray, cv::Mat(), Options(300)), expected));
  p.LeaveInterruptPending("orb_level_accel");
  p.LeaveInterruptPending("orb_patch_accel");
  driver.SoftReset();
  EXPECT_TRUE(test::OrbFeaturesEqual(Extract(driver, gray, cv::Mat(), Options(300)), expected));
  // Without the soft reset the stale event ends the first wait before the pass ran: refused, not misread.
  p.LeaveInterruptPending("orb_level_accel");
  try {
    Extract(driver, gray, cv::Mat(), Options(300));
    FAIL() << "a stale interrupt was taken for the end of a pass";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("interrupt without the done bit"), std::string::npos) << e.what();
  }
}

// One fault injected after a clean first frame: the next call must fall back with `reason_part` in the reason and
// identical features, and stay in software.
void ExpectFallback(const std::function<void(FakeOrbPlatform&)>& inject, const std::string& reason_part) {
  FakeEngine fake = MakeEngine(Options(300), ReferenceOrbKernels());
  OrbAccelEngine& orb = *fake.engine;
  const cv::Mat gray = Noise(320, 240, 5);
  const OrbFeatures expected = ExtractOrbGolden(gray, cv::Mat(), Options(300));
  ASSERT_TRUE(test::OrbFeaturesEqual(orb.Extract(gray, cv::Mat()), expected));
  ASSERT_EQ(orb.fallback().last_backend(), "fake") << orb.fallback().last_reason();
  EXPECT_EQ(orb.LastRun().backend, "fake");
  EXPECT_FALSE(orb.LastRun().phases.empty());
  inject(*fake.platform);
  EXPECT_TRUE(test::OrbFeaturesEqual(orb.Extract(gray, cv::Mat()), expected));
  EXPECT_EQ(orb.fallback().last_backend(), "software");
  EXPECT_EQ(orb.LastRun().backend, "software");
  EXPECT_EQ(orb.Name(), "sw");
  EXPECT_NE(orb.fallback().last_reason().find(reason_part), std::string::npos) << orb.fallback().last_reason();
  const int runs = fake.platform->runs("orb_level_accel");
  EXPECT_TRUE(test::OrbFeaturesEqual(orb.Extract(gray, cv::Mat()), expected));
  EXPECT_EQ(orb.fallback().last_backend(), "software");
  EXPECT_EQ(fake.platform->runs("orb_level_accel"), runs);
}

TEST(OrbAccelEngine, LevelHangTimesOutAndFallsBack) {
  ExpectFallback([](FakeOrbPlatform& p) { p.faults("orb_level_accel").hang = true; },
                 "orb_level_accel at 0x40000000: level 0 pass (320x240) did not complete within 5");
}

TEST(OrbAccelEngine, PatchHangTimesOutAndFallsBack) {
  ExpectFallback([](FakeOrbPlatform& p) { p.faults("orb_patch_accel").hang = true; },
                 "orb_patch_accel at 0x40010000: Harris pass of level 0");
}

TEST(OrbAccelEngine, AxiErrorStatusIsReportedAndFallsBack) {
  ExpectFallback([](FakeOrbPlatform& p) { p.faults("orb_patch_accel").status_or = regs::orb_patch::kStatusAxiError; },
                 "axi_error: a burst was answered SLVERR/DECERR); the pass read [0x1");
  ExpectFallback([](FakeOrbPlatform& p) { p.faults("orb_level_accel").status_or = regs::orb_level::kStatusOverflow; },
                 "overflow");
}

TEST(OrbAccelEngine, RegisterSlaveErrorIsReportedWithTheAddress) {
  ExpectFallback([](FakeOrbPlatform& p) { p.faults("orb_patch_accel").slverr_address = 0x4001'0000 + regs::orb_patch::kKpCount; },
                 "SLVERR at " + std::to_string(0x4001'0000 + regs::orb_patch::kKpCount));
}

// Kernels that write one wrong record once `corrupt` is set: the driver must refuse the frame (naming the record's
// bus address) and the fallback must give the golden result.
void ExpectCorruptionCaught(bool describe, const std::string& reason_part) {
  auto corrupt = std::make_shared<bool>(false);
  test::FakeOrbKernels kernels = ReferenceOrbKernels();
  if (describe) {
    kernels.patch = [inner = kernels.patch, corrupt](const std::map<uint32_t, uint32_t>& args, test::FakeDdr& ddr) {
      auto out = inner(args, ddr);
      if (*corrupt && args.at(regs::orb_patch::kMode) == 1) {
        ddr.At(args.at(regs::orb_patch::kOutAddr), 48)[8] ^= 0x01;  // the angle bin of record 0
      }
      return out;
    };
  } else {
    kernels.level = [inner = kernels.level, corrupt](const std::map<uint32_t, uint32_t>& args, test::FakeDdr& ddr) {
      auto out = inner(args, ddr);
      if (*corrupt && out.at(regs::orb_level::kCornerCount) >= 2) {
        uint8_t* records = ddr.At(args.at(regs::orb_level::kCornerAddr), 8);
        uint8_t first[4];
        std::memcpy(first, records, 4);  // swap records 0 and 1: no longer raster order
        std::memcpy(records, records + 4, 4);
        std::memcpy(records + 4, first, 4);
      }
      return out;
    };
  }
  FakeEngine fake = MakeEngine(Options(300), kernels);
  OrbAccelEngine& orb = *fake.engine;
  const cv::Mat gray = Noise(320, 240, 6);
  const OrbFeatures expected = ExtractOrbGolden(gray, cv::Mat(), Options(300));
  ASSERT_TRUE(test::OrbFeaturesEqual(orb.Extract(gray, cv::Mat()), expected));
  ASSERT_EQ(orb.fallback().last_backend(), "fake");
  *corrupt = true;
  EXPECT_TRUE(test::OrbFeaturesEqual(orb.Extract(gray, cv::Mat()), expected));
  EXPECT_EQ(orb.fallback().last_backend(), "software");
  const std::string& reason = orb.fallback().last_reason();
  EXPECT_NE(reason.find(reason_part), std::string::npos) << reason;
  EXPECT_NE(reason.find(" at 0x1"), std::string::npos) << reason;
}

TEST(OrbAccelEngine, InconsistentDescribeRecordIsRefusedWithTheAddress) {
  ExpectCorruptionCaught(true, "describe record 0 of level 0");
}

TEST(OrbAccelEngine, CornerRecordsOutOfOrderAreRefusedWithTheAddress) {
  ExpectCorruptionCaught(false, "corner record 1");
}

TEST(OrbAccelEngine, MissingDeviceFallsBackAtConstruction) {
  FakeEngine fake = MakeEngine(Options(100), ReferenceOrbKernels(), 8u << 20, false);
  OrbAccelEngine& orb = *fake.engine;
  EXPECT_FALSE(orb.accelerated());
  EXPECT_EQ(orb.Name(), "sw");
  const cv::Mat gray = Noise(200, 150, 1);
  EXPECT_TRUE(test::OrbFeaturesEqual(orb.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(100))));
  EXPECT_EQ(orb.fallback().last_backend(), "software");
  EXPECT_NE(orb.fallback().last_reason().find("no device 'orb_patch_accel'"), std::string::npos)
      << orb.fallback().last_reason();
  EXPECT_EQ(fake.platform->runs("orb_level_accel"), 0);
}

// Two engines made from one accelerator share its platform and its fault state: a fault of one sends both to
// software.
TEST(OrbAccelEngine, EnginesOfOneAcceleratorShareThePlatformAndTheFaultState) {
  auto owned = std::make_unique<FakeOrbPlatform>(ReferenceOrbKernels());
  FakeOrbPlatform* platform = owned.get();
  const auto accelerator = accel::Accelerator::OnPlatform(std::move(owned), Quiet());
  OrbAccelEngine a(Options(300), accelerator), b(Options(200), accelerator);
  EXPECT_EQ(a.platform(), platform);
  EXPECT_EQ(b.platform(), platform);
  const cv::Mat gray = Noise(320, 240, 7);
  ASSERT_TRUE(test::OrbFeaturesEqual(a.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(300))));
  ASSERT_TRUE(test::OrbFeaturesEqual(b.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(200))));
  EXPECT_EQ(a.fallback().last_backend(), "fake");
  EXPECT_EQ(b.fallback().last_backend(), "fake");
  platform->faults("orb_patch_accel").hang = true;
  EXPECT_TRUE(test::OrbFeaturesEqual(a.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(300))));
  EXPECT_EQ(a.fallback().last_backend(), "software");
  EXPECT_EQ(accelerator->FaultCount(OrbKernelSite().kernel), 1);
  platform->faults("orb_patch_accel").hang = false;
  const int runs = platform->runs("orb_level_accel");
  EXPECT_TRUE(test::OrbFeaturesEqual(b.Extract(gray, cv::Mat()), ExtractOrbGolden(gray, cv::Mat(), Options(200))));
  EXPECT_EQ(b.fallback().last_backend(), "software");
  EXPECT_EQ(b.fallback().software_reason(), "accelerator failed");
  EXPECT_FALSE(b.accelerated());
  EXPECT_EQ(platform->runs("orb_level_accel"), runs);  // b no longer reaches the IPs
}

}  // namespace
}  // namespace covis::drivers
