// The twin's plumbing (GP0 crossbar, PG021-style DMA, DDR model, interrupt lines) driven through the device
// interface and the AxiDma driver, on the loopback top (MM2S stream fed back into S2MM).
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "drivers/device/axi_dma.h"
#include "sim/device/sim_platform.h"
#include "sw/core/error.h"

namespace covis::drivers {
namespace {

using namespace std::chrono_literals;
using sim::SimOptions;
using sim::SimPlatform;

SimOptions Loopback(int length_bits = 23) {
  SimOptions o;
  o.twin.top = "loopback";
  o.twin.dma_length_bits = length_bits;
  o.twin.ddr.size_bytes = 4 << 20;
  return o;
}

std::vector<uint8_t> RandomBytes(size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<uint8_t> v(n);
  for (auto& b : v) b = static_cast<uint8_t>(rng());
  return v;
}

struct Loop {
  explicit Loop(const SimOptions& o, int dma_bits = 23)
      : platform(o), device(platform.Open("loopback_dma")), dma(*device, AxiDmaOptions{dma_bits, 1000us},
                                                                platform.dma_region()) {
    dma.Reset();
  }
  SimPlatform platform;
  std::unique_ptr<Device> device;
  AxiDma dma;
};

TEST(PlTwin, LoopbackCopiesThroughDdrStreamAndBack) {
  Loop loop(Loopback());
  for (size_t bytes : {size_t{8}, size_t{1000}, size_t{4096 + 24}, size_t{100000}}) {
    auto src = loop.platform.Allocate(bytes, 64);
    auto dst = loop.platform.Allocate(bytes, 64);
    const auto data = RandomBytes(bytes, static_cast<unsigned>(bytes));
    std::copy(data.begin(), data.end(), src->data());
    src->SyncForDevice();
    const uint64_t before = loop.platform.Counters()->cycles;
    loop.dma.StartS2mm(*dst, bytes);
    loop.dma.StartMm2s(*src, bytes);
    EXPECT_EQ(loop.dma.WaitS2mm(10ms), bytes);
    const uint64_t cycles = loop.platform.Counters()->cycles - before;
    // The 8-bit loopback stream moves one byte per cycle: the copy cannot be faster than that.
    EXPECT_GE(cycles, bytes);
    dst->SyncForCpu();
    EXPECT_TRUE(std::equal(data.begin(), data.end(), dst->data())) << bytes << " bytes";
    RecordProperty("cycles_" + std::to_string(bytes), std::to_string(cycles));
  }
  const FabricCounters c = *loop.platform.Counters();
  EXPECT_GT(c.CyclesPerSecond(), 0.0);
  std::printf("twin speed: %.2f M simulated cycles/s (host CPU time), %llu cycles, %.3f ms fabric time at %.0f MHz\n",
              c.CyclesPerSecond() / 1e6, static_cast<unsigned long long>(c.cycles), c.FabricSeconds() * 1e3,
              c.clock_hz / 1e6);
}

TEST(PlTwin, ThousandOpenCloseCyclesLeakNothing) {
  // Platform, devices and buffers created and destroyed 1000 times, some buffers outliving their platform, every
  // tenth round with a transfer; afterwards no file descriptor is left open (LeakSanitizer checks the heap in the
  // sanitizer build) and a platform's whole DMA region can be handed out again in one piece.
  SimOptions o = Loopback();
  o.twin.ddr.size_bytes = 64 << 10;
  size_t fds = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++fds;
  std::unique_ptr<DmaBuffer> survivor;
  for (int i = 0; i < 1000; ++i) {
    Loop loop(o);
    auto src = loop.platform.Allocate(512, 64);
    auto dst = loop.platform.Allocate(512, 64);
    if (i % 10 == 0) {
      src->data()[0] = static_cast<uint8_t>(i);
      src->SyncForDevice();
      loop.dma.StartS2mm(*dst, 512);
      loop.dma.StartMm2s(*src, 512);
      ASSERT_EQ(loop.dma.WaitS2mm(1ms), 512u);
      dst->SyncForCpu();
      ASSERT_EQ(dst->data()[0], static_cast<uint8_t>(i));
    }
    survivor = std::move(src);  // destroyed in the next round, after its platform
    auto whole_after = [&] {
      dst.reset();
      survivor.reset();
      return loop.platform.Allocate(o.twin.ddr.size_bytes, 64);
    };
    if (i % 100 == 99) {
      ASSERT_EQ(whole_after()->bus_address(), loop.platform.dma_region().bus_base);
    }
  }
  survivor.reset();
  size_t after = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator("/proc/self/fd")) ++after;
  EXPECT_EQ(after, fds);
}

TEST(PlTwin, BuffersNeedExplicitSync) {
  Loop loop(Loopback());
  auto src = loop.platform.Allocate(64, 64);
  auto dst = loop.platform.Allocate(64, 64);
  std::fill_n(src->data(), 64, 0xAB);
  // No SyncForDevice: the DDR still holds zeros, which is what the DMA moves.
  loop.dma.StartS2mm(*dst, 64);
  loop.dma.StartMm2s(*src, 64);
  ASSERT_EQ(loop.dma.WaitS2mm(1ms), 64u);
  std::fill_n(dst->data(), 64, 0x11);
  EXPECT_EQ(dst->data()[0], 0x11);  // not synced yet
  dst->SyncForCpu();
  EXPECT_EQ(dst->data()[0], 0x00);
}

TEST(PlTwin, UnmappedAddressIsDecodeErrorNamingTheAddress) {
  SimPlatform platform(Loopback());
  auto dma = platform.Open("loopback_dma");
  EXPECT_NO_THROW(dma->Read32(dma::kMm2sSr));
  // Slot 0 is empty in the loopback top.
  sim::PlTwin& twin = platform.twin();
  uint32_t value = 0;
  EXPECT_EQ(twin.Read32(0x4000'0010u, &value), sim::AxiResp::kDecErr);
  EXPECT_EQ(twin.Write32(0x4005'0000u, 1), sim::AxiResp::kDecErr);
  EXPECT_EQ(twin.Read32(0x3FFF'FFFCu, &value), sim::AxiResp::kDecErr);
  EXPECT_THROW(platform.Open("fast_accel"), DeviceError);
  try {
    dma->Read32(0x1'0000);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("0x00010000"), std::string::npos) << e.what();
  }
}

TEST(PlTwin, StatusRegistersFollowPg021) {
  SimPlatform platform(Loopback());
  auto dev = platform.Open("loopback_dma");
  // After reset both channels are halted, DMACR has its reset value.
  EXPECT_EQ(dev->Read32(dma::kMm2sCr), 0x0001'0000u);
  EXPECT_EQ(dev->Read32(dma::kMm2sSr) & dma::kSrHalted, dma::kSrHalted);
  AxiDma dma(*dev, AxiDmaOptions{}, platform.dma_region());
  dma.Reset();
  EXPECT_EQ(dev->Read32(dma::kS2mmSr) & (dma::kSrHalted | dma::kSrIdle), dma::kSrIdle);
}

TEST(PlTwin, ShortLengthRegisterTruncatesSilentlySoTheDriverRefuses) {
  // A 14-bit build: the register keeps 14 bits, 20000 becomes 3616.
  Loop loop(Loopback(14), 23);  // a driver misconfigured with 23 bits does not catch it...
  auto src = loop.platform.Allocate(20000, 64);
  auto dst = loop.platform.Allocate(20000, 64);
  loop.dma.StartS2mm(*dst, 20000);
  EXPECT_EQ(loop.device->Read32(dma::kS2mmLength), 20000u & 0x3FFFu);
  loop.dma.Reset();
  // ...the driver configured with the real width refuses before touching a register.
  AxiDma right(*loop.device, AxiDmaOptions{14, 1000us}, loop.platform.dma_region());
  const uint64_t before = loop.platform.Counters()->cycles;
  try {
    right.StartMm2s(*src, 20000);
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("14-bit length register"), std::string::npos) << e.what();
  }
  EXPECT_EQ(loop.platform.Counters()->cycles, before);
}

class FakeBuffer : public DmaBuffer {
 public:
  FakeBuffer(uint64_t address, size_t size) : address_(address), bytes_(size) {}
  uint8_t* data() override { return bytes_.data(); }
  uint64_t bus_address() const override { return address_; }
  size_t size() const override { return bytes_.size(); }
  void SyncForDevice() override {}
  void SyncForCpu() override {}

 private:
  uint64_t address_;
  std::vector<uint8_t> bytes_;
};

TEST(PlTwin, MisalignedAndOutOfRegionBuffersAreRefusedBeforeHardware) {
  Loop loop(Loopback());
  const uint64_t before = loop.platform.Counters()->cycles;
  const DmaRegion region = loop.platform.dma_region();
  FakeBuffer misaligned(region.bus_base + 4, 64);
  FakeBuffer outside(region.bus_base + region.size - 32, 64);
  FakeBuffer below(0x0010'0000, 64);
  for (DmaBuffer* b : std::initializer_list<DmaBuffer*>{&misaligned, &outside, &below}) {
    EXPECT_THROW(loop.dma.StartMm2s(*b, 64), DeviceError);
    EXPECT_THROW(loop.dma.StartS2mm(*b, 64), DeviceError);
  }
  EXPECT_EQ(loop.platform.Counters()->cycles, before);
}

TEST(PlTwin, DdrDecodeAndSlaveErrorsAreReportedWithTheAddress) {
  Loop loop(Loopback());
  auto dst = loop.platform.Allocate(256, 64);
  // A transfer the driver would refuse, programmed by hand: read from beyond the DDR model.
  const uint32_t beyond = static_cast<uint32_t>(loop.platform.dma_region().bus_base + loop.platform.dma_region().size);
  loop.dma.StartS2mm(*dst, 256);
  loop.device->Write32(dma::kMm2sSa, beyond);
  loop.device->Write32(dma::kMm2sLength, 256);
  loop.platform.twin().Run(200);
  EXPECT_NE(loop.device->Read32(dma::kMm2sSr) & dma::kSrDecErr, 0u);
  EXPECT_EQ(loop.device->Read32(dma::kMm2sSr) & dma::kSrHalted, dma::kSrHalted);

  // SLVERR on the write side.
  loop.dma.Reset();
  auto src = loop.platform.Allocate(256, 64);
  loop.platform.twin().ddr().faults().slverr_begin = dst->bus_address();
  loop.platform.twin().ddr().faults().slverr_end = dst->bus_address() + 8;
  loop.dma.StartS2mm(*dst, 256);
  loop.dma.StartMm2s(*src, 256);
  try {
    loop.dma.WaitS2mm(1ms);
    FAIL();
  } catch (const DeviceError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("DMASlvErr"), std::string::npos) << what;
    char address[16];
    std::snprintf(address, sizeof(address), "0x%08llx", static_cast<unsigned long long>(dst->bus_address()));
    EXPECT_NE(what.find(address), std::string::npos) << what;
  }
}

TEST(PlTwin, PacketLongerThanBufferIsInternalError) {
  Loop loop(Loopback());
  auto src = loop.platform.Allocate(512, 64);
  auto dst = loop.platform.Allocate(512, 64);
  loop.dma.StartS2mm(*dst, 256);
  loop.dma.StartMm2s(*src, 512);
  try {
    loop.dma.WaitS2mm(1ms);
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("DMAIntErr"), std::string::npos) << e.what();
  }
}

TEST(PlTwin, HangsEndInATimeoutNotAHang) {
  for (int fault = 0; fault < 3; ++fault) {
    Loop loop(Loopback());
    auto src = loop.platform.Allocate(1024, 64);
    auto dst = loop.platform.Allocate(1024 + 64, 64);
    if (fault == 0) loop.platform.twin().ddr().faults().hang_reads = true;
    if (fault == 1) loop.platform.twin().ddr().faults().hang_writes = true;
    if (fault == 2) loop.platform.twin().SetDropTlast(true);
    loop.dma.StartS2mm(*dst, 1024 + 64);
    loop.dma.StartMm2s(*src, 1024);
    const uint64_t before = loop.platform.Counters()->cycles;
    EXPECT_THROW(loop.dma.WaitS2mm(100us), DeviceError) << "fault " << fault;
    // 100 us at 150 MHz
    EXPECT_GE(loop.platform.Counters()->cycles - before, 15000u);
    // A fabric reset brings the DMA back once the fault is gone.
    loop.platform.twin().ddr().faults() = sim::DdrFaults{};
    loop.platform.twin().SetDropTlast(false);
    ASSERT_TRUE(loop.platform.ResetFabric());
    loop.dma.Reset();
    loop.dma.StartS2mm(*dst, 1024);
    loop.dma.StartMm2s(*src, 1024);
    EXPECT_EQ(loop.dma.WaitS2mm(1ms), 1024u) << "fault " << fault;
  }
}

TEST(PlTwin, InterruptStaysMaskedUntilReEnabled) {
  Loop loop(Loopback());
  auto src = loop.platform.Allocate(64, 64);
  auto dst = loop.platform.Allocate(64, 64);
  loop.dma.StartS2mm(*dst, 64);
  loop.dma.StartMm2s(*src, 64);
  ASSERT_TRUE(loop.device->WaitInterrupt(1ms));
  // Not acknowledged, not re-enabled: like UIO, the next wait sees nothing.
  EXPECT_FALSE(loop.device->WaitInterrupt(10us));
  loop.device->EnableInterrupt();
  // Still pending at the IP (level interrupt): fires at once.
  EXPECT_TRUE(loop.device->WaitInterrupt(10us));
}

TEST(PlTwin, OptionsAreChecked) {
  SimOptions o = Loopback();
  o.twin.top = "nope";
  EXPECT_THROW(SimPlatform{o}, InputError);
  o = Loopback();
  o.twin.dma_length_bits = 30;
  EXPECT_THROW(SimPlatform{o}, InputError);
  o = Loopback();
  o.twin.ddr.bytes_per_cycle = 0;
  EXPECT_THROW(SimPlatform{o}, InputError);
}

TEST(PlTwin, BandwidthLimitSlowsTransfers) {
  // A 64-bit stream would be memory bound; the 8-bit loopback is stream bound at 1 B/cycle, so a DDR of
  // 0.25 B/cycle must make it about 4x slower (reads and writes share the budget: 8x). Ratios, same run.
  auto measure = [](double bytes_per_cycle) {
    SimOptions o = Loopback();
    o.twin.ddr.bytes_per_cycle = bytes_per_cycle;
    Loop loop(o);
    auto src = loop.platform.Allocate(8192, 64);
    auto dst = loop.platform.Allocate(8192, 64);
    const uint64_t before = loop.platform.Counters()->cycles;
    loop.dma.StartS2mm(*dst, 8192);
    loop.dma.StartMm2s(*src, 8192);
    EXPECT_EQ(loop.dma.WaitS2mm(10ms), 8192u);
    return static_cast<double>(loop.platform.Counters()->cycles - before);
  };
  const double fast = measure(8.0);
  const double slow = measure(0.25);
  EXPECT_GT(slow / fast, 4.0);
}

}  // namespace
}  // namespace covis::drivers
