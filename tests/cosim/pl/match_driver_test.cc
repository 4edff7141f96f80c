// The matcher driver on the twin of the PL (match_accel + 64-bit stream DMA + DDR model): k-NN identical to the
// golden model on real ORB descriptors (tiling, query chunks, keep_train, ties), and every fault ends in a timeout
// or a reported error with the address, a reset and an identical software result.
#include <gtest/gtest.h>

#include <cstdio>

#include "drivers/match/accelerated_match.h"
#include "drivers/match/match_driver.h"
#include "regs/match_regs.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/match/knn_golden.h"
#include "tests/support/register_override.h"
#include "tests/support/test_data.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::drivers {
namespace {

using namespace std::chrono_literals;
using match::DescriptorView;
using match::KnnResult;
using match::Metric;

AccelOptions Sim() {
  AccelOptions o;
  o.backend = AccelBackend::kSim;
  o.sim.twin.top = "match";
  o.sim.twin.ddr.size_bytes = 16 << 20;
  o.timeout = 20ms;  // fabric time: 1000x1000 Hamming 2-NN needs about 0.3 ms at 150 MHz
  o.log = false;
  return o;
}

DescriptorView View(const cv::Mat& m) {
  return DescriptorView{m.data, m.rows, m.cols, m.step[0]};
}

SimPlatform& Twin(AcceleratedMatch& m) { return dynamic_cast<SimPlatform&>(*m.platform()); }

KnnResult Golden(Metric metric, const cv::Mat& query, const cv::Mat& train, int k) {
  return match::GoldenKnn(metric, View(query), View(train), k);
}

KnnResult Accelerated(AcceleratedMatch& m, Metric metric, const cv::Mat& query, const cv::Mat& train, int k) {
  m.SetTrain(metric, View(train));
  return m.Search(View(query), k);
}

TEST(MatchDriver, RealOrbEqualsTheGoldenModel) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  AcceleratedMatch accel(Sim());
  ASSERT_EQ(accel.Name(), "sim") << accel.last_fallback_reason();
  // graf1 against graf2..4 and the first KITTI pair: k = 4 (all ranks), then k = 2 from the same train set.
  std::vector<size_t> picks = {0, 1, 2};
  for (size_t i = 0; i < pairs.size(); ++i) {
    if (pairs[i].name.rfind("kitti", 0) == 0) {
      picks.push_back(i);
      break;
    }
  }
  for (size_t i : picks) {
    const test::DescriptorPair& p = pairs[i];
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, p.query, p.train, 4), test::GoldenK4(i)) << p.name;
    ASSERT_EQ(accel.last_backend(), "sim") << accel.last_fallback_reason();
    EXPECT_EQ(accel.Search(View(p.query), 2), test::Prefix(test::GoldenK4(i), 2)) << p.name;
    const MatchRunStats s = accel.last_run();
    EXPECT_EQ(s.runs, 1) << p.name;
    EXPECT_EQ(s.train_uploads, 0) << p.name << ": the second search must reuse the train set on chip";
    EXPECT_GT(s.cycles, s.core_cycles);  // register traffic and the DMA's start-up are on top of the IP's count
    const AccelRunStats r = accel.LastRunStats();
    EXPECT_EQ(r.backend, "sim");
    EXPECT_EQ(r.fabric_cycles, s.cycles);
    EXPECT_EQ(r.clock_hz, 150e6);
    std::printf("%s: %dx%d Hamming 2-NN (train kept on chip): %llu cycles = %.3f ms simulated fabric time at "
                "150 MHz (IP %llu); twin ran %.2f M cycles/s\n",
                p.name.c_str(), p.query.rows, p.train.rows, static_cast<unsigned long long>(s.cycles),
                static_cast<double>(s.cycles) / 150e3, static_cast<unsigned long long>(s.core_cycles),
                static_cast<double>(s.cycles) / s.wall_seconds / 1e6);
  }
}

TEST(MatchDriver, TilesQueryChunksAndTiesMergeExactly) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  const test::DescriptorPair& p = pairs.front();
  {
    // Train tiles of 300 rows: four runs merged in train order.
    MatchDriverOptions d;
    d.max_tile_rows = 300;
    AcceleratedMatch accel(Sim(), d);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, p.query, p.train, 4), test::GoldenK4(0));
    EXPECT_EQ(accel.last_backend(), "sim") << accel.last_fallback_reason();
    EXPECT_EQ(accel.last_run().runs, (p.train.rows + 299) / 300);
    EXPECT_EQ(accel.last_run().train_uploads, accel.last_run().runs);
  }
  {
    // A 13-bit DMA length register (8191 bytes): tiles of at most 1022 rows less the queries' room, queries in
    // chunks; later chunks of a tile search the train set kept on chip.
    AccelOptions o = Sim();
    o.sim.twin.dma_length_bits = 13;
    AcceleratedMatch accel(o);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, p.query, p.train, 3), test::Prefix(test::GoldenK4(0), 3));
    EXPECT_EQ(accel.last_backend(), "sim") << accel.last_fallback_reason();
    EXPECT_GT(accel.last_run().runs, accel.last_run().train_uploads);
    EXPECT_GT(accel.last_run().train_uploads, 1);
  }
  {
    // Few values per byte: many equal distances, ties across tile borders, and fewer train rows than k.
    MatchDriverOptions d;
    d.max_tile_rows = 7;
    AcceleratedMatch accel(Sim(), d);
    const cv::Mat q = test::RandomDescriptors(70, 32, 2, 1), t = test::RandomDescriptors(40, 32, 2, 2);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, t, 4), Golden(Metric::kHamming, q, t, 4));
    const cv::Mat t3 = test::RandomDescriptors(3, 32, 4, 3);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, t3, 4), Golden(Metric::kHamming, q, t3, 4));
    const cv::Mat q_short = test::RandomDescriptors(50, 17, 4, 4), t_short = test::RandomDescriptors(90, 17, 4, 5);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, q_short, t_short, 2), Golden(Metric::kHamming, q_short, t_short, 2));
    EXPECT_EQ(accel.last_backend(), "sim") << accel.last_fallback_reason();
  }
}

TEST(MatchDriver, SquaredL2OnBytesEqualsTheGoldenModel) {
  AcceleratedMatch accel(Sim());
  // SHOT352-sized rows (44 beats each), and a short odd size.
  for (int dims : {352, 13}) {
    const cv::Mat q = test::RandomDescriptors(40, dims, 256, 10 + dims), t = test::RandomDescriptors(300, dims, 256, 20 + dims);
    EXPECT_EQ(Accelerated(accel, Metric::kSquaredL2U8, q, t, 2), Golden(Metric::kSquaredL2U8, q, t, 2)) << dims;
    EXPECT_EQ(accel.last_backend(), "sim") << accel.last_fallback_reason();
  }
}

TEST(MatchDriver, EmptySetsAndBadRequests) {
  AcceleratedMatch accel(Sim());
  const cv::Mat q = test::RandomDescriptors(5, 32, 256, 1);
  const uint64_t before = Twin(accel).Counters()->cycles;
  EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, cv::Mat(0, 32, CV_8UC1), 2), KnnResult(2, 5));
  EXPECT_EQ(Twin(accel).Counters()->cycles, before);  // nothing to ask the IP
  accel.SetTrain(Metric::kHamming, View(q));
  EXPECT_THROW(accel.Search(View(q), 5), InputError);
  EXPECT_THROW(accel.Search(View(test::RandomDescriptors(5, 16, 256, 2)), 1), InputError);
  EXPECT_THROW(accel.SetTrain(Metric::kHamming, View(test::RandomDescriptors(5, 64, 256, 3))), InputError);
  EXPECT_FALSE(accel.Supports(Metric::kSquaredL2U8, 353, 1));
  EXPECT_TRUE(accel.Supports(Metric::kSquaredL2U8, 352, 4));
  EXPECT_EQ(accel.Name(), "sim");  // bad requests are not device faults
}

// Runs one fault: the first search after `inject` must fall back with `reason_part` in the reason and give the
// golden result; later searches stay in software.
void ExpectFallback(const std::function<void(SimPlatform&)>& inject, const std::string& reason_part,
                    AccelOptions options = Sim()) {
  options.timeout = 1ms;  // 200 x 300 Hamming needs about 3,000 cycles = 0.02 ms
  options.log = true;     // the warning is part of the contract: checked below
  AcceleratedMatch accel(options);
  const cv::Mat q = test::RandomDescriptors(200, 32, 256, 5), t = test::RandomDescriptors(300, 32, 256, 6);
  testing::internal::CaptureStderr();
  ASSERT_EQ(Accelerated(accel, Metric::kHamming, q, t, 2), Golden(Metric::kHamming, q, t, 2));
  ASSERT_EQ(accel.last_backend(), "sim") << accel.last_fallback_reason();
  const std::string announce = testing::internal::GetCapturedStderr();
  EXPECT_NE(announce.find("matcher ran on the sim accelerator"), std::string::npos) << announce;
  inject(Twin(accel));
  const uint64_t before = Twin(accel).Counters()->cycles;
  testing::internal::CaptureStderr();
  EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, t, 2), Golden(Metric::kHamming, q, t, 2));
  const std::string warning = testing::internal::GetCapturedStderr();
  // One warning naming the fault and the PL reset; the wait ended within the timeout (1 ms = 150,000 cycles per
  // wait, a few waits at most), not in a process hang.
  EXPECT_NE(warning.find("warning: matcher accelerator failed"), std::string::npos) << warning;
  EXPECT_NE(warning.find("PL reset (sim)"), std::string::npos) << warning;
  EXPECT_LT(Twin(accel).Counters()->cycles - before, 1'000'000u);
  EXPECT_EQ(accel.last_backend(), "software");
  EXPECT_EQ(accel.Name(), "software");
  EXPECT_EQ(accel.LastRunStats().backend, "software");
  EXPECT_EQ(accel.LastRunStats().fabric_cycles, 0u);
  EXPECT_NE(accel.last_fallback_reason().find(reason_part), std::string::npos) << accel.last_fallback_reason();
  EXPECT_EQ(accel.Search(View(q), 3), Golden(Metric::kHamming, q, t, 3));
  EXPECT_EQ(accel.last_backend(), "software");
}

std::string Hex(uint64_t v) {
  char text[32];
  std::snprintf(text, sizeof(text), "0x%08llx", static_cast<unsigned long long>(v));
  return text;
}

TEST(MatchDriver, DdrThatStopsAnsweringHangsTheIpAndTimesOut) {
  // The IP never gets its input, so it never finishes: the wait ends at the timeout, not in a process hang.
  ExpectFallback([](SimPlatform& p) { p.twin().ddr().faults().hang_reads = true; }, "did not complete within");
}

TEST(MatchDriver, MissingTlastOverrunsTheBufferAndIsReported) {
  // Without TLAST the S2MM channel fills the result buffer and flags the overrun (PG021 DMAIntErr).
  ExpectFallback([](SimPlatform& p) { p.twin().SetDropTlast(true); }, "DMAIntErr");
}

TEST(MatchDriver, SlaveErrorIsReportedWithTheAddress) {
  ExpectFallback(
      [](SimPlatform& p) {
        p.twin().ddr().faults().slverr_begin = p.dma_region().bus_base;
        p.twin().ddr().faults().slverr_end = p.dma_region().bus_base + p.dma_region().size;
      },
      "DMASlvErr");
  // The input buffer is the first allocation of the DMA region: the error names its bus address.
  ExpectFallback(
      [](SimPlatform& p) {
        p.twin().ddr().faults().slverr_begin = p.dma_region().bus_base;
        p.twin().ddr().faults().slverr_end = p.dma_region().bus_base + 8;
      },
      "from " + Hex(Sim().sim.twin.ddr.base_address));
}

TEST(MatchDriver, CorruptResultsAreADecodeErrorWithTheAddress) {
  ExpectFallback([](SimPlatform& p) { p.twin().ddr().faults().write_xor = 0x0000'0100'0000'0100ull; },
                 "result beat");
}

// A device tree that maps match_dma where the bitstream has nothing: every access is a decode error.
class MisplacedDevice : public Device {
 public:
  MisplacedDevice(SimPlatform& platform, DeviceInfo info) : platform_(platform), info_(std::move(info)) {}
  const DeviceInfo& info() const override { return info_; }
  uint32_t Read32(uint32_t offset) override {
    uint32_t v = 0;
    Check(platform_.twin().Read32(static_cast<uint32_t>(info_.base_address + offset), &v), offset);
    return v;
  }
  void Write32(uint32_t offset, uint32_t value) override {
    Check(platform_.twin().Write32(static_cast<uint32_t>(info_.base_address + offset), value), offset);
  }
  void EnableInterrupt() override {}
  bool WaitInterrupt(std::chrono::microseconds) override { return false; }

 private:
  void Check(sim::AxiResp resp, uint32_t offset) {
    if (resp != sim::AxiResp::kOkay) {
      throw DeviceError(std::string("AXI ") + sim::AxiRespName(resp) + " at " + Hex(info_.base_address + offset));
    }
  }
  SimPlatform& platform_;
  DeviceInfo info_;
};

class MisplacingPlatform : public SimPlatform {
 public:
  explicit MisplacingPlatform(const SimOptions& o) : SimPlatform(o) {}
  std::unique_ptr<Device> Open(const std::string& name) override {
    if (name != "match_dma") return SimPlatform::Open(name);
    return std::make_unique<MisplacedDevice>(*this, DeviceInfo{name, 0x4002'0000u, 0x1'0000u, "wrong DT node"});
  }
};

TEST(MatchDriver, DecodeErrorOfAMisplacedDeviceNamesTheAddress) {
  MisplacingPlatform platform(Sim().sim);
  try {
    MatchDriver driver(platform, MatchDriverOptions{});
    FAIL() << "opened a DMA at an unmapped address";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("DECERR at 0x40020000"), std::string::npos) << e.what();
  }
}

TEST(MatchDriver, TransfersTheDmaCannotDoAreRefusedBeforeHardware) {
  AccelOptions o = Sim();
  o.sim.twin.dma_length_bits = 9;  // 511 bytes: not one 352-byte SHOT row plus one query
  AcceleratedMatch accel(o);
  const cv::Mat q = test::RandomDescriptors(4, 352, 256, 1), t = test::RandomDescriptors(6, 352, 256, 2);
  const uint64_t before = Twin(accel).Counters()->cycles;
  EXPECT_EQ(Accelerated(accel, Metric::kSquaredL2U8, q, t, 1), Golden(Metric::kSquaredL2U8, q, t, 1));
  EXPECT_EQ(accel.last_backend(), "software");
  EXPECT_NE(accel.last_fallback_reason().find("9-bit length register"), std::string::npos) << accel.last_fallback_reason();
  // Nothing ran on the fabric for the refused call except the reset that follows a fault.
  EXPECT_LE(Twin(accel).Counters()->cycles - before, 16u);
}

// A platform whose match_accel answers another ID or version: the driver must refuse it (tests/support/register_override.h).
test::RegisterOverridePlatform Overriding(const SimOptions& o, uint32_t offset, uint32_t value) {
  return test::RegisterOverridePlatform(o, "match_accel", offset, value);
}

TEST(MatchDriver, IdOrVersionMismatchIsRefused) {
  const SimOptions o = Sim().sim;
  {
    auto p = Overriding(o, regs::match::kId, 0x4641'5354);  // the FAST IP's ID
    EXPECT_THROW(MatchDriver(p, MatchDriverOptions{}), DeviceError);
  }
  {
    // The next major than the one the generated header (and the driver) speaks.
    const uint32_t next_major = (regs::match::kVersionValue >> 16) + 1;
    auto p = Overriding(o, regs::match::kVersion, next_major << 16);
    try {
      MatchDriver driver(p, MatchDriverOptions{});
      FAIL();
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("major " + std::to_string(next_major)), std::string::npos) << e.what();
    }
  }
  {
    auto p = Overriding(o, regs::match::kVersion, regs::match::kVersionValue + 1);  // a newer minor is fine
    EXPECT_NO_THROW(MatchDriver(p, MatchDriverOptions{}));
  }
}

TEST(MatchDriver, ATwinWithoutTheMatcherFallsBack) {
  AccelOptions o = Sim();
  o.sim.twin.top = "loopback";
  AcceleratedMatch accel(o);
  EXPECT_EQ(accel.Name(), "software");
  const cv::Mat q = test::RandomDescriptors(20, 32, 256, 1), t = test::RandomDescriptors(30, 32, 256, 2);
  EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, t, 2), Golden(Metric::kHamming, q, t, 2));
  EXPECT_EQ(accel.last_backend(), "software");
  EXPECT_EQ(accel.LastRunStats().backend, "software");
}

}  // namespace
}  // namespace covis::drivers
