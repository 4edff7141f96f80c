// sim/pl DdrModel: the seeded random stalls (DdrOptions::stall_*): data still arrives intact, a VALID once shown is
// never withdrawn before its handshake, the same seed repeats the same schedule, and bad probabilities are refused.

#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "sim/pl/ddr_model.h"
#include "sw/core/error.h"

namespace covis::sim {
namespace {

constexpr uint32_t kBase = 0x1000'0000;

DdrOptions Small() {
  DdrOptions options;
  options.size_bytes = 1u << 20;
  return options;
}

// A small AXI master: writes `bursts` bursts of 1..16 beats, then reads them back, with RREADY / BREADY dropped at
// random (its own seed) so that withheld-but-shown VALIDs are exercised. Returns the cycles used.
struct Traffic {
  uint64_t cycles = 0;
  bool data_ok = true;
  bool valid_withdrawn = false;
};

Traffic RunTraffic(DdrModel& ddr, int bursts, uint32_t master_seed) {
  std::mt19937 rng(master_seed);
  std::vector<int> lens(bursts);
  for (int& l : lens) l = int(rng() % 16) + 1;
  std::vector<uint32_t> addr(bursts);
  uint32_t a = kBase;
  for (int i = 0; i < bursts; ++i) {
    addr[i] = a;
    a += 8u * lens[i];
  }
  auto word = [](uint32_t address) { return (uint64_t(address) << 32) ^ 0x5A5A'1234'0000'0000ull ^ address; };
  Traffic t;
  AxiMasterOut m;
  int aw_next = 0, w_burst = 0, w_beat = 0, b_left = bursts, ar_next = 0, r_burst = 0, r_beat = 0;
  bool prev_rvalid = false, prev_rready = false, prev_bvalid = false, prev_bready = false;
  while ((b_left > 0 || r_burst < bursts) && t.cycles < 200000) {
    const AxiSlaveOut& o = ddr.out();
    // AXI: a VALID shown and not taken must still be shown.
    if ((prev_rvalid && !prev_rready && !o.rvalid) || (prev_bvalid && !prev_bready && !o.bvalid)) {
      t.valid_withdrawn = true;
    }
    m.awvalid = aw_next < bursts;
    m.awaddr = m.awvalid ? addr[aw_next] : 0;
    m.awlen = m.awvalid ? uint8_t(lens[aw_next] - 1) : 0;
    m.wvalid = w_burst < aw_next;
    const uint32_t waddr = m.wvalid ? addr[w_burst] + 8u * w_beat : 0;
    m.wdata = word(waddr);
    m.wstrb = 0xFF;
    m.wlast = m.wvalid && w_beat == lens[w_burst] - 1;
    m.bready = rng() % 3 != 0;
    m.arvalid = b_left == 0 && ar_next < bursts;  // read back only after every write is answered
    m.araddr = m.arvalid ? addr[ar_next] : 0;
    m.arlen = m.arvalid ? uint8_t(lens[ar_next] - 1) : 0;
    m.rready = rng() % 3 != 0;
    // Handshakes of this edge.
    const bool aw = m.awvalid && o.awready, w = m.wvalid && o.wready, b = o.bvalid && m.bready;
    const bool ar = m.arvalid && o.arready, r = o.rvalid && m.rready;
    if (r) {
      if (o.rdata != word(addr[r_burst] + 8u * r_beat) || o.rresp != 0) t.data_ok = false;
      if (++r_beat == lens[r_burst]) {
        r_beat = 0;
        ++r_burst;
      }
    }
    prev_rvalid = o.rvalid;
    prev_rready = m.rready;
    prev_bvalid = o.bvalid;
    prev_bready = m.bready;
    ddr.Step(m);
    if (aw) ++aw_next;
    if (w && ++w_beat == lens[w_burst]) {
      w_beat = 0;
      ++w_burst;
    }
    if (b) --b_left;
    if (ar) ++ar_next;
    ++t.cycles;
  }
  if (b_left > 0 || r_burst < bursts) t.data_ok = false;
  return t;
}

TEST(DdrModelTest, StallsKeepDataAndAxiRules) {
  DdrOptions options = Small();
  options.SetAllStalls(0.4, 11);
  DdrModel ddr(options);
  const Traffic t = RunTraffic(ddr, 200, 3);
  EXPECT_TRUE(t.data_ok);
  EXPECT_FALSE(t.valid_withdrawn);
  for (int c = 0; c < 5; ++c) EXPECT_GT(ddr.stall_cycles(c), 0u) << "channel " << c;

  DdrModel quiet{Small()};
  const Traffic q = RunTraffic(quiet, 200, 3);
  EXPECT_TRUE(q.data_ok);
  EXPECT_FALSE(q.valid_withdrawn);
  for (int c = 0; c < 5; ++c) EXPECT_EQ(quiet.stall_cycles(c), 0u) << "stalls must default to off";
  EXPECT_GT(t.cycles, q.cycles) << "stalls at 0.4 must cost cycles";
}

TEST(DdrModelTest, SameSeedSameSchedule) {
  DdrOptions options = Small();
  options.SetAllStalls(0.3, 5);
  DdrModel a(options), b(options);
  const uint64_t ca = RunTraffic(a, 100, 9).cycles, cb = RunTraffic(b, 100, 9).cycles;
  EXPECT_EQ(ca, cb);
  options.stall_seed = 6;
  DdrModel c(options);
  const Traffic tc = RunTraffic(c, 100, 9);
  EXPECT_TRUE(tc.data_ok);
  EXPECT_NE(a.stall_cycles(1), c.stall_cycles(1)) << "another seed, another schedule";
}

TEST(DdrModelTest, RefusesBadStallProbabilities) {
  DdrOptions options;
  options.stall_r = 0.96;
  try {
    options.Check();
    FAIL() << "0.96 accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("stall_r"), std::string::npos) << e.what();
  }
  options.stall_r = 0.0;
  options.stall_aw = -0.1;
  EXPECT_THROW(DdrModel{options}, InputError);
}

// The random faults of a fault-injection run: counted, seeded (the same seed, the same faults), off by default;
// a hang stops the traffic (the PL reset ending it is shown by the drivers' retry tests).
TEST(DdrModelTest, RandomFaultsAreCountedAndSeeded) {
  DdrModel clean(Small());
  EXPECT_TRUE(RunTraffic(clean, 200, 4).data_ok);
  EXPECT_EQ(clean.injected().total(), 0u);

  DdrOptions errors = Small();
  errors.fault_slverr = errors.fault_decerr = 0.05;
  errors.fault_seed = 3;
  DdrModel a(errors), b(errors);
  EXPECT_FALSE(RunTraffic(a, 200, 4).data_ok);  // some read bursts come back with an error response
  RunTraffic(b, 200, 4);
  EXPECT_GT(a.injected().slverr, 0u);
  EXPECT_GT(a.injected().decerr, 0u);
  EXPECT_EQ(a.injected().hang, 0u);
  EXPECT_EQ(a.injected().slverr, b.injected().slverr);
  EXPECT_EQ(a.injected().decerr, b.injected().decerr);

  DdrOptions hangs = Small();
  hangs.fault_hang = 0.5;
  DdrModel h(hangs);
  EXPECT_FALSE(RunTraffic(h, 50, 4).data_ok);  // stops answering: the traffic never completes
  EXPECT_GT(h.injected().hang, 0u);
  DdrOptions bad = Small();
  bad.fault_hang = 0.6;
  EXPECT_THROW(DdrModel{bad}, InputError);
}

}  // namespace
}  // namespace covis::sim
