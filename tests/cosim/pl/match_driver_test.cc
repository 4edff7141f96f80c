// The matcher driver on the twin of the PL (match_accel + 64-bit stream DMA + DDR model), through covis::Matcher's
// accelerated engine: k-NN identical to the golden model on real ORB descriptors (tiling, query chunks,
// keep_train, ties), and every fault ends in a timeout or a reported error with the address, a reset and an
// identical software result.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "drivers/device/hex.h"
#include "drivers/match/match_driver.h"
#include "regs/match_regs.h"
#include "sim/device/sim_platform.h"
#include "sw/accel/accelerator.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/match/knn_golden.h"
#include "sw/match/match_accel_engine.h"
#include "tests/support/board_fakes.h"
#include "tests/support/register_override.h"
#include "tests/support/test_data.h"
#include "tests/unit/match/real_descriptors.h"

namespace covis::drivers {
namespace {

using namespace std::chrono_literals;
using covis::match::DescriptorView;
using covis::match::KnnResult;
using covis::match::MatchAccelEngine;
using covis::match::Metric;
using sim::SimOptions;
using sim::SimPlatform;

accel::AccelOptions Sim() {
  accel::AccelOptions o;
  o.backend = accel::Backend::kSim;
  o.sim.twin.top = "match";
  o.sim.twin.ddr.size_bytes = 16 << 20;
  o.timeout = 20ms;  // fabric time: 1000x1000 Hamming 2-NN needs about 0.3 ms at 150 MHz
  o.log = false;
  return o;
}

// The accelerated engine on an accelerator of its own, and the twin it opened.
struct Engine {
  explicit Engine(const accel::AccelOptions& options = Sim(), const MatchDriverOptions& driver = {})
      : accelerator(accel::Accelerator::Create(options)), engine(accelerator, {}, driver) {}
  SimPlatform& twin() {
    Platform* p = accelerator->OpenedPlatform(covis::match::MatcherSite());
    if (!p) throw std::logic_error("the twin is opened by the first SetTrain");
    return dynamic_cast<SimPlatform&>(*p);
  }
  const std::string& backend() const { return engine.fallback().last_backend(); }
  const std::string& reason() const { return engine.fallback().last_reason(); }

  std::shared_ptr<accel::Accelerator> accelerator;
  MatchAccelEngine engine;
};

DescriptorView View(const cv::Mat& m) {
  return DescriptorView{m.data, m.rows, m.cols, m.step[0]};
}

KnnResult Golden(Metric metric, const cv::Mat& query, const cv::Mat& train, int k) {
  return covis::match::GoldenKnn(metric, View(query), View(train), k);
}

KnnResult Accelerated(Engine& e, Metric metric, const cv::Mat& query, const cv::Mat& train, int k) {
  e.engine.SetTrain(metric, View(train));
  return e.engine.Search(View(query), k);
}

TEST(MatchDriver, RealOrbEqualsTheGoldenModel) {
  const auto& pairs = test::RealOrbPairs();
  COVIS_REQUIRE_DATA(pairs);
  Engine accel;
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
    ASSERT_EQ(accel.engine.Name(), "sim") << accel.reason();
    ASSERT_EQ(accel.backend(), "sim") << accel.reason();
    EXPECT_EQ(accel.engine.Search(View(p.query), 2), test::Prefix(test::GoldenK4(i), 2)) << p.name;
    const MatchRunStats s = accel.engine.last_driver_run();
    EXPECT_EQ(s.runs, 1) << p.name;
    EXPECT_EQ(s.train_uploads, 0) << p.name << ": the second search must reuse the train set on chip";
    EXPECT_GT(s.cycles, s.core_cycles);  // register traffic and the DMA's start-up are on top of the IP's count
    const AccelRunStats r = accel.engine.LastRunStats();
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
    Engine accel(Sim(), d);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, p.query, p.train, 4), test::GoldenK4(0));
    EXPECT_EQ(accel.backend(), "sim") << accel.reason();
    EXPECT_EQ(accel.engine.last_driver_run().runs, (p.train.rows + 299) / 300);
    EXPECT_EQ(accel.engine.last_driver_run().train_uploads, accel.engine.last_driver_run().runs);
  }
  {
    // A 13-bit DMA length register (8191 bytes): tiles of at most 1022 rows less the queries' room, queries in
    // chunks; later chunks of a tile search the train set kept on chip.
    accel::AccelOptions o = Sim();
    o.sim.twin.dma_length_bits = 13;
    Engine accel(o);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, p.query, p.train, 3), test::Prefix(test::GoldenK4(0), 3));
    EXPECT_EQ(accel.backend(), "sim") << accel.reason();
    EXPECT_GT(accel.engine.last_driver_run().runs, accel.engine.last_driver_run().train_uploads);
    EXPECT_GT(accel.engine.last_driver_run().train_uploads, 1);
  }
  {
    // Few values per byte: many equal distances, ties across tile borders, and fewer train rows than k.
    MatchDriverOptions d;
    d.max_tile_rows = 7;
    Engine accel(Sim(), d);
    const cv::Mat q = test::RandomDescriptors(70, 32, 2, 1), t = test::RandomDescriptors(40, 32, 2, 2);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, t, 4), Golden(Metric::kHamming, q, t, 4));
    const cv::Mat t3 = test::RandomDescriptors(3, 32, 4, 3);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, t3, 4), Golden(Metric::kHamming, q, t3, 4));
    const cv::Mat q_short = test::RandomDescriptors(50, 17, 4, 4), t_short = test::RandomDescriptors(90, 17, 4, 5);
    EXPECT_EQ(Accelerated(accel, Metric::kHamming, q_short, t_short, 2), Golden(Metric::kHamming, q_short, t_short, 2));
    EXPECT_EQ(accel.backend(), "sim") << accel.reason();
  }
}

TEST(MatchDriver, SquaredL2OnBytesEqualsTheGoldenModel) {
  Engine accel;
  // SHOT352-sized rows (44 beats each), and a short odd size.
  for (int dims : {352, 13}) {
    const cv::Mat q = test::RandomDescriptors(40, dims, 256, 10 + dims), t = test::RandomDescriptors(300, dims, 256, 20 + dims);
    EXPECT_EQ(Accelerated(accel, Metric::kSquaredL2U8, q, t, 2), Golden(Metric::kSquaredL2U8, q, t, 2)) << dims;
    EXPECT_EQ(accel.backend(), "sim") << accel.reason();
  }
}

TEST(MatchDriver, EmptySetsAndBadRequests) {
  Engine accel;
  const cv::Mat q = test::RandomDescriptors(5, 32, 256, 1);
  EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, q, 2), Golden(Metric::kHamming, q, q, 2));  // opens the driver
  accel.engine.SetTrain(Metric::kHamming, View(cv::Mat(0, 32, CV_8UC1)));
  const uint64_t before = accel.twin().Counters()->cycles;
  EXPECT_EQ(accel.engine.Search(View(q), 2), KnnResult(2, 5));
  EXPECT_EQ(accel.twin().Counters()->cycles, before);  // nothing to ask the IP
  accel.engine.SetTrain(Metric::kHamming, View(cv::Mat()));
  EXPECT_EQ(accel.engine.Search(View(cv::Mat()), 2), KnnResult(2, 0));  // no sizes at all: nothing to refuse
  accel.engine.SetTrain(Metric::kHamming, View(q));
  EXPECT_THROW(accel.engine.Search(View(q), 5), InputError);
  EXPECT_THROW(accel.engine.Search(View(test::RandomDescriptors(5, 16, 256, 2)), 1), InputError);
  // 64-byte binary descriptors are fine for the software engine, not for the IP (1..32 bytes).
  accel.engine.SetTrain(Metric::kHamming, View(test::RandomDescriptors(5, 64, 256, 3)));
  EXPECT_THROW(accel.engine.Search(View(test::RandomDescriptors(2, 64, 256, 4)), 1), InputError);
  EXPECT_NE(match::RequestError(match::Metric::kSquaredL2, 353, 1), "");
  EXPECT_EQ(match::RequestError(match::Metric::kSquaredL2, 352, 4), "");
  EXPECT_NE(match::RequestError(match::Metric::kHamming, 32, 5), "");
  EXPECT_EQ(accel.engine.Name(), "sim");  // bad requests are not device faults
  EXPECT_FALSE(accel.accelerator->Faulted("matcher"));
}

// Runs one fault: the first search after `inject` must fall back with `reason_part` in the reason and give the
// golden result; later searches stay in software.
void ExpectFallback(const std::function<void(SimPlatform&)>& inject, const std::string& reason_part,
                    accel::AccelOptions options = Sim()) {
  options.timeout = 1ms;  // 200 x 300 Hamming needs about 3,000 cycles = 0.02 ms
  options.log = true;     // the warning is part of the contract: checked below
  options.on_fault = accel::OnFault::kFallBack;
  Engine accel(options);
  const cv::Mat q = test::RandomDescriptors(200, 32, 256, 5), t = test::RandomDescriptors(300, 32, 256, 6);
  testing::internal::CaptureStderr();
  ASSERT_EQ(Accelerated(accel, Metric::kHamming, q, t, 2), Golden(Metric::kHamming, q, t, 2));
  ASSERT_EQ(accel.backend(), "sim") << accel.reason();
  const std::string announce = testing::internal::GetCapturedStderr();
  EXPECT_NE(announce.find("matcher ran on the sim accelerator"), std::string::npos) << announce;
  inject(accel.twin());
  const uint64_t before = accel.twin().Counters()->cycles;
  testing::internal::CaptureStderr();
  EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, t, 2), Golden(Metric::kHamming, q, t, 2));
  const std::string warning = testing::internal::GetCapturedStderr();
  // One warning naming the fault and the PL reset; the wait ended within the timeout (1 ms = 150,000 cycles per
  // wait, a few waits at most), not in a process hang.
  EXPECT_NE(warning.find("warning: matcher accelerator failed"), std::string::npos) << warning;
  EXPECT_NE(warning.find("PL reset (sim)"), std::string::npos) << warning;
  EXPECT_LT(accel.twin().Counters()->cycles - before, 1'000'000u);
  EXPECT_EQ(accel.backend(), "software");
  EXPECT_EQ(accel.engine.Name(), "bf");
  EXPECT_EQ(accel.engine.LastRunStats().backend, "software");
  EXPECT_EQ(accel.engine.LastRunStats().fabric_cycles, 0u);
  EXPECT_NE(accel.reason().find(reason_part), std::string::npos) << accel.reason();
  EXPECT_EQ(accel.engine.Search(View(q), 3), Golden(Metric::kHamming, q, t, 3));
  EXPECT_EQ(accel.backend(), "software");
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

// Found by fuzz_match_records: a beat with the empty slot's all-ones index but another distance was taken for an
// empty slot. One train row and k = 4 leave ranks 1..3 empty; flipping the lowest distance bit of every beat the IP
// writes keeps rank 0 plausible (wrong by one, undetectable) and makes the empty slots corrupt.
TEST(MatchDriver, CorruptEmptySlotIsADecodeError) {
  accel::AccelOptions options = Sim();
  options.timeout = 1ms;
  options.on_fault = accel::OnFault::kFallBack;
  Engine accel(options);
  const cv::Mat q = test::RandomDescriptors(20, 32, 256, 7), t = test::RandomDescriptors(1, 32, 256, 8);
  ASSERT_EQ(Accelerated(accel, Metric::kHamming, q, t, 4), Golden(Metric::kHamming, q, t, 4));
  ASSERT_EQ(accel.backend(), "sim") << accel.reason();
  accel.twin().twin().ddr().faults().write_xor = uint64_t{1} << 32;
  EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, t, 4), Golden(Metric::kHamming, q, t, 4));
  EXPECT_EQ(accel.backend(), "software");
  EXPECT_NE(accel.reason().find("result beat"), std::string::npos) << accel.reason();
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
  accel::AccelOptions o = Sim();
  o.sim.twin.dma_length_bits = 9;  // 511 bytes: not one 352-byte SHOT row plus one query
  o.on_fault = accel::OnFault::kFallBack;
  Engine accel(o);
  const cv::Mat q = test::RandomDescriptors(4, 352, 256, 1), t = test::RandomDescriptors(6, 352, 256, 2);
  accel.engine.SetTrain(Metric::kSquaredL2U8, View(t));
  // The driver is opened on the first search: start counting after it, at a search the driver refuses.
  accel.engine.Search(View(cv::Mat(0, 352, CV_8UC1)), 1);
  const uint64_t before = accel.twin().Counters()->cycles;
  EXPECT_EQ(accel.engine.Search(View(q), 1), Golden(Metric::kSquaredL2U8, q, t, 1));
  EXPECT_EQ(accel.backend(), "software");
  EXPECT_NE(accel.reason().find("9-bit length register"), std::string::npos) << accel.reason();
  // Nothing ran on the fabric for the refused call except the reset that follows a fault.
  EXPECT_LE(accel.twin().Counters()->cycles - before, 16u);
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

// ---- What a board has that the twin has not (tests/support/board_fakes.h) ----

using test::UioInterrupt;
using test::WrappingPlatform;

constexpr match::Metric kHamming = match::Metric::kHamming;  // the driver's metric

match::ByteRows Rows(const cv::Mat& m) { return match::ByteRows{m.data, m.rows, m.cols, m.step[0]}; }

// The Vitis export of match_accel has no ID, VERSION, LANES, TRAIN_WORDS or L2_LANES register.
WrappingPlatform::Wrap AsVitisExport(std::vector<std::string> compatible, std::map<std::string, uint32_t> properties) {
  return test::AsVitisExport("match_accel",
                             {regs::match::kId, regs::match::kVersion, regs::match::kLanes, regs::match::kTrainWords,
                              regs::match::kL2Lanes},
                             std::move(compatible), std::move(properties));
}

const std::vector<std::string> kMatchNode{"covis,match-accel-2", "generic-uio"};

TEST(MatchDriver, BoardTwinSlotsCarryTheOverlaysCompatibles) {
  SimPlatform twin(Sim().sim);
  std::map<std::string, std::vector<std::string>> compatible;
  for (const auto& info : twin.List()) compatible[info.name] = info.compatible;
  EXPECT_EQ(compatible["match_accel"], (std::vector<std::string>{MatchAccelCompatible(), "generic-uio"}));
  EXPECT_EQ(compatible["match_dma"], (std::vector<std::string>{kAxiDmaCompatible, "generic-uio"}));
  MatchDriver driver(twin, MatchDriverOptions{});
  EXPECT_TRUE(driver.identity().by_registers);
  EXPECT_TRUE(driver.identity().by_device_tree);
}

// The block design instantiates the Vitis export; its register map has no ID, VERSION or parameter registers, so
// the driver identifies match_accel by the overlay's compatible and takes LANES and TRAIN_WORDS from its cells.
TEST(MatchDriver, BoardVitisExportWithoutIdRegistersIsIdentifiedByItsNode) {
  const SimOptions o = Sim().sim;
  const cv::Mat q = test::RandomDescriptors(60, 32, 256, 31), t = test::RandomDescriptors(500, 32, 256, 32);
  SimPlatform plain(o);
  MatchDriver reference(plain, MatchDriverOptions{});
  const auto expected = reference.Search(kHamming, Rows(q), Rows(t), 3);
  {
    WrappingPlatform p(o, AsVitisExport(kMatchNode, {{"covis,lanes", 26}, {"covis,train-words", 4096}}));
    MatchDriver driver(p, MatchDriverOptions{});
    EXPECT_EQ(driver.version(), 0u);
    EXPECT_TRUE(driver.identity().by_device_tree);
    EXPECT_FALSE(driver.identity().by_registers);
    EXPECT_EQ(driver.lanes(), 26u);
    EXPECT_EQ(driver.train_words(), 4096u);
    EXPECT_EQ(driver.Search(kHamming, Rows(q), Rows(t), 3), expected);
    EXPECT_EQ(driver.last_run().runs, 1);
  }
  {
    // The node's capacity is what the driver tiles by: 128 train words of 256 bits hold 128 rows of 32 bytes.
    WrappingPlatform p(o, AsVitisExport(kMatchNode, {{"covis,lanes", 26}, {"covis,train-words", 128}}));
    MatchDriver driver(p, MatchDriverOptions{});
    EXPECT_EQ(driver.TileRows(kHamming, 32), 128);
    EXPECT_EQ(driver.Search(kHamming, Rows(q), Rows(t), 3), expected);
    EXPECT_EQ(driver.last_run().runs, 4);
  }
  {
    WrappingPlatform p(o, AsVitisExport(kMatchNode, {{"covis,lanes", 26}}));
    try {
      MatchDriver driver(p, MatchDriverOptions{});
      FAIL() << "no TRAIN_WORDS from anywhere";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("\"covis,train-words\""), std::string::npos) << e.what();
    }
  }
  {
    WrappingPlatform p(o, AsVitisExport({"generic-uio"}, {{"covis,lanes", 26}, {"covis,train-words", 4096}}));
    try {
      MatchDriver driver(p, MatchDriverOptions{});
      FAIL() << "an IP without ID registers under a node that does not name it";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("does not name the IP"), std::string::npos) << e.what();
    }
  }
  {
    WrappingPlatform p(o, AsVitisExport({"covis,fast-accel-1", "generic-uio"}, {{"covis,lanes", 26}}));
    try {
      MatchDriver driver(p, MatchDriverOptions{});
      FAIL() << "a node naming another IP";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("not \"covis,match-accel-2\""), std::string::npos) << e.what();
    }
  }
}

TEST(MatchDriver, BoardInterruptsLeftPendingAreClearedAtStartAndBySoftReset) {
  std::vector<UioInterrupt*> lines;
  WrappingPlatform p(Sim().sim, test::WithLeftInterrupts({"match_accel", "match_dma"}, &lines));
  const cv::Mat q = test::RandomDescriptors(40, 32, 256, 41), t = test::RandomDescriptors(90, 32, 256, 42);
  SimPlatform plain(Sim().sim);
  const auto expected = MatchDriver(plain, MatchDriverOptions{}).Search(kHamming, Rows(q), Rows(t), 2);
  MatchDriver driver(p, MatchDriverOptions{});
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(driver.Search(kHamming, Rows(q), Rows(t), 2), expected);
  EXPECT_EQ(driver.Search(kHamming, Rows(q), Rows(t), 2), expected);
  for (auto* line : lines) line->Left();
  driver.SoftReset();
  EXPECT_EQ(driver.Search(kHamming, Rows(q), Rows(t), 2), expected);
  // Without the soft reset, a stale DMA event ends the wait before the transfer did: refused, not misread.
  for (auto* line : lines) line->Left();
  try {
    driver.Search(kHamming, Rows(q), Rows(t), 2);
    FAIL() << "a stale interrupt was taken for the end of the transfer";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("interrupt without S2MM completion"), std::string::npos) << e.what();
  }
}

// The IP's line carries done only (IER), so a wake whose ISR lacks the done bit is not the end of the run: its
// STATUS and CYCLES may be another run's.
TEST(MatchDriver, BoardInterruptWithoutTheDoneBitIsRefused) {
  auto p = Overriding(Sim().sim, regs::match::kIsr, 0);
  MatchDriver driver(p, MatchDriverOptions{});
  const cv::Mat q = test::RandomDescriptors(10, 32, 256, 43);
  try {
    driver.Search(kHamming, Rows(q), Rows(q), 2);
    FAIL() << "a wake without done was taken for the end of the run";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("interrupt without the done bit (ISR 0x00000000"), std::string::npos)
        << e.what();
  }
}

// S2MM can complete while MM2S still holds input the IP never took (PG021: MM2S_DMASR Idle stays 0): the run did
// not consume what it was given, so its results are not trusted.
TEST(MatchDriver, BoardMm2sThatDidNotFinishIsRefusedAfterACleanStatus) {
  test::RegisterOverridePlatform p(Sim().sim, "match_dma", dma::kMm2sSr, 0);
  MatchDriver driver(p, MatchDriverOptions{});
  const cv::Mat q = test::RandomDescriptors(10, 32, 256, 44);
  try {
    driver.Search(kHamming, Rows(q), Rows(q), 2);
    FAIL() << "results were taken while MM2S had not completed";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("has not completed"), std::string::npos) << e.what();
  }
}

TEST(MatchDriver, ATwinWithoutTheMatcherFallsBack) {
  accel::AccelOptions o = Sim();
  o.sim.twin.top = "loopback";
  o.on_fault = accel::OnFault::kFallBack;
  Engine accel(o);
  const cv::Mat q = test::RandomDescriptors(20, 32, 256, 1), t = test::RandomDescriptors(30, 32, 256, 2);
  EXPECT_EQ(Accelerated(accel, Metric::kHamming, q, t, 2), Golden(Metric::kHamming, q, t, 2));
  EXPECT_EQ(accel.backend(), "software");
  EXPECT_EQ(accel.engine.Name(), "bf");
  EXPECT_EQ(accel.engine.LastRunStats().backend, "software");
  EXPECT_NE(accel.reason().find("match_accel"), std::string::npos) << accel.reason();
}

}  // namespace
}  // namespace covis::drivers
