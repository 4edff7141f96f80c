#include "tests/cosim/orb_patch/orb_patch_harness.h"

#include <deque>
#include <random>

// Verilator's runtime headers are not -Wextra clean; they are not ours to fix.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <verilated.h>

#include "Vorb_patch_accel.h"
#pragma GCC diagnostic pop
#include "regs/orb_patch_regs.h"
#include "sim/common/hls_control_master.h"
#include "sw/core/error.h"
#include "drivers/device/hex.h"

namespace covis::test {

namespace regs = covis::regs::orb_patch;

struct OrbPatchRtl::Impl {
  OrbPatchRtlOptions options;
  sim::DdrModel ddr;
  std::unique_ptr<VerilatedContext> context;
  std::unique_ptr<Vorb_patch_accel> top;
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> uniform{0.0, 1.0};
  uint64_t cycles = 0;
  uint64_t read_bursts = 0, write_bursts = 0;
  std::vector<std::string> violations;

  // Protocol state: a VALID without its handshake must hold its payload; W beats must match the AW lengths.
  bool ar_pending = false, aw_pending = false, w_pending = false;
  uint32_t ar_addr = 0, aw_addr = 0;
  uint8_t ar_len = 0, aw_len = 0;
  uint64_t w_data = 0;
  bool w_last = false;
  std::deque<int> w_beats_expected;  // beats of every accepted AW not fully written yet
  int w_beat = 0;

  explicit Impl(const OrbPatchRtlOptions& o) : options(o), ddr(o.ddr), rng(o.seed) {
    if (!(o.stall_probability >= 0.0 && o.stall_probability <= 0.9)) {
      throw InputError("OrbPatchRtlOptions.stall_probability must be in [0, 0.9], got " +
                       std::to_string(o.stall_probability));
    }
    context = std::make_unique<VerilatedContext>();
    top = std::make_unique<Vorb_patch_accel>(context.get(), "orb_patch_accel");
    top->ap_clk = 0;
    top->ap_rst_n = 0;
    sim::IdleControlPort(*top);
    top->s_axi_control_WSTRB = 0xF;
    for (int i = 0; i < 8; ++i) Tick();
    top->ap_rst_n = 1;
    Tick();
  }
  ~Impl() { top->final(); }


  void Violation(const std::string& what) {
    if (violations.size() < 20) violations.push_back("cycle " + std::to_string(cycles) + ": " + what);
  }

  void CheckBurst(const char* channel, uint32_t addr, uint8_t len) {
    if (addr % 8 != 0) Violation(std::string(channel) + " address " + Hex(addr, 1) + " not 8-byte aligned");
    if (len > 15) Violation(std::string(channel) + " burst of " + std::to_string(len + 1) + " beats (> 16)");
    if ((addr & 0xFFFu) + 8u * (len + 1u) > 4096u) {
      Violation(std::string(channel) + " burst at " + Hex(addr, 1) + " of " + std::to_string(len + 1) +
                " beats crosses a 4 KiB boundary");
    }
  }

  // One fabric cycle: random gates, the IP's combinational outputs for this cycle's inputs, checks, clock edge.
  void Tick() {
    const double p = options.stall_probability;
    const bool g_ar = p == 0.0 || uniform(rng) >= p;
    const bool g_r = p == 0.0 || uniform(rng) >= p;
    const bool g_aw = p == 0.0 || uniform(rng) >= p;
    const bool g_w = p == 0.0 || uniform(rng) >= p;
    const bool g_b = p == 0.0 || uniform(rng) >= p;

    const sim::AxiSlaveOut& s = ddr.out();
    top->m_axi_gmem_ARREADY = s.arready && g_ar;
    top->m_axi_gmem_RDATA = s.rdata;
    top->m_axi_gmem_RRESP = s.rresp;
    top->m_axi_gmem_RLAST = s.rlast;
    top->m_axi_gmem_RVALID = s.rvalid && g_r;
    top->m_axi_gmem_AWREADY = s.awready && g_aw;
    top->m_axi_gmem_WREADY = s.wready && g_w;
    top->m_axi_gmem_BRESP = s.bresp;
    top->m_axi_gmem_BVALID = s.bvalid && g_b;
    top->eval();

    sim::AxiMasterOut m;
    m.araddr = top->m_axi_gmem_ARADDR;
    m.arlen = top->m_axi_gmem_ARLEN;
    m.arvalid = top->m_axi_gmem_ARVALID && g_ar;
    m.rready = top->m_axi_gmem_RREADY && g_r;
    m.awaddr = top->m_axi_gmem_AWADDR;
    m.awlen = top->m_axi_gmem_AWLEN;
    m.awvalid = top->m_axi_gmem_AWVALID && g_aw;
    m.wdata = top->m_axi_gmem_WDATA;
    m.wstrb = top->m_axi_gmem_WSTRB;
    m.wlast = top->m_axi_gmem_WLAST;
    m.wvalid = top->m_axi_gmem_WVALID && g_w;
    m.bready = top->m_axi_gmem_BREADY && g_b;
    CheckProtocol(m);

    ddr.Step(m);
    top->ap_clk = 1;
    top->eval();
    top->ap_clk = 0;
    top->eval();
    ++cycles;
  }

  void CheckProtocol(const sim::AxiMasterOut& m) {
    const bool arvalid = top->m_axi_gmem_ARVALID, awvalid = top->m_axi_gmem_AWVALID, wvalid = top->m_axi_gmem_WVALID;
    if (ar_pending && (!arvalid || m.araddr != ar_addr || m.arlen != ar_len)) Violation("ARVALID/ARADDR/ARLEN changed before ARREADY");
    if (aw_pending && (!awvalid || m.awaddr != aw_addr || m.awlen != aw_len)) Violation("AWVALID/AWADDR/AWLEN changed before AWREADY");
    if (w_pending && (!wvalid || m.wdata != w_data || m.wlast != w_last)) Violation("WVALID/WDATA/WLAST changed before WREADY");
    if (top->m_axi_gmem_ARSIZE != 3 || top->m_axi_gmem_ARBURST != 1 || top->m_axi_gmem_AWSIZE != 3 ||
        top->m_axi_gmem_AWBURST != 1) {
      Violation("SIZE/BURST not 8-byte INCR");
    }
    const bool ar_fire = arvalid && top->m_axi_gmem_ARREADY;
    const bool aw_fire = awvalid && top->m_axi_gmem_AWREADY;
    const bool w_fire = wvalid && top->m_axi_gmem_WREADY;
    ar_pending = arvalid && !ar_fire;
    aw_pending = awvalid && !aw_fire;
    w_pending = wvalid && !w_fire;
    ar_addr = m.araddr;
    ar_len = m.arlen;
    aw_addr = m.awaddr;
    aw_len = m.awlen;
    w_data = m.wdata;
    w_last = m.wlast;
    if (ar_fire) {
      CheckBurst("AR", m.araddr, m.arlen);
      ++read_bursts;
    }
    if (aw_fire) {
      CheckBurst("AW", m.awaddr, m.awlen);
      w_beats_expected.push_back(m.awlen + 1);
      ++write_bursts;
    }
    if (w_fire) {
      if (w_beats_expected.empty()) {
        Violation("W beat before its AW");
      } else {
        ++w_beat;
        const bool last = w_beat == w_beats_expected.front();
        if (m.wlast != last) Violation(last ? "WLAST missing on the last beat" : "WLAST before the last beat");
        if (m.wstrb != 0xFF) Violation("WSTRB not 0xFF");
        if (last) {
          w_beats_expected.pop_front();
          w_beat = 0;
        }
      }
    }
  }

  uint8_t Write32(uint32_t offset, uint32_t value) {
    return static_cast<uint8_t>(sim::ControlWrite(*top, [this] { Tick(); }, offset, value, "orb_patch_accel"));
  }

  uint8_t Read32(uint32_t offset, uint32_t* value) {
    return static_cast<uint8_t>(sim::ControlRead(*top, [this] { Tick(); }, offset, value, "orb_patch_accel"));
  }

  uint32_t Read32(uint32_t offset) {
    uint32_t v = 0;
    const uint8_t resp = Read32(offset, &v);
    if (resp != 0) throw DeviceError("orb_patch_accel: read of " + Hex(offset, 1) + " answered " + std::to_string(resp));
    return v;
  }

  OrbPatchRun Run(const OrbPatchArgs& a) {
    const std::pair<uint32_t, uint32_t> writes[] = {
        {regs::kMode, a.mode},         {regs::kLevelAddr, a.level_addr}, {regs::kLevelStride, a.level_stride},
        {regs::kBlurAddr, a.blur_addr}, {regs::kBlurStride, a.blur_stride}, {regs::kWidth, a.width},
        {regs::kHeight, a.height},     {regs::kKpAddr, a.kp_addr},       {regs::kKpCount, a.kp_count},
        {regs::kOutAddr, a.out_addr},  {regs::kGie, 1},                  {regs::kIer, regs::kIrqDone}};
    for (const auto& [offset, value] : writes) {
      if (Write32(offset, value) != 0) throw DeviceError("orb_patch_accel: write to " + Hex(offset, 1) + " refused");
    }
    const uint64_t read0 = ddr.bytes_read(), written0 = ddr.bytes_written();
    const uint64_t rb0 = read_bursts, wb0 = write_bursts;
    Write32(regs::kCtrl, regs::kCtrlStart);
    const uint64_t start = cycles;
    while (!top->__SYM__interrupt) {
      if (cycles - start > options.timeout_cycles) {
        throw DeviceError("orb_patch_accel: no done interrupt within " + std::to_string(options.timeout_cycles) +
                          " cycles");
      }
      Tick();
    }
    OrbPatchRun run;
    run.sim_cycles = cycles - start;
    run.interrupt = true;
    const uint32_t ctrl = Read32(regs::kCtrl);
    if (!(ctrl & regs::kCtrlDone)) throw DeviceError("orb_patch_accel: interrupt without ap_done (CTRL " + Hex(ctrl, 1) + ")");
    run.status = Read32(regs::kStatus);
    run.cycles = Read32(regs::kCycles);
    Write32(regs::kIsr, regs::kIrqDone);  // toggle-on-write: clears the done bit
    if (top->__SYM__interrupt) throw DeviceError("orb_patch_accel: interrupt still high after the ISR write");
    run.bytes_read = ddr.bytes_read() - read0;
    run.bytes_written = ddr.bytes_written() - written0;
    run.read_bursts = read_bursts - rb0;
    run.write_bursts = write_bursts - wb0;
    if (!violations.empty()) {
      std::string all;
      for (const auto& v : violations) all += "\n  " + v;
      throw DeviceError("orb_patch_accel: AXI protocol violations:" + all);
    }
    return run;
  }
};

OrbPatchRtl::OrbPatchRtl(const OrbPatchRtlOptions& options) : impl_(std::make_unique<Impl>(options)) {}
OrbPatchRtl::~OrbPatchRtl() = default;
sim::DdrModel& OrbPatchRtl::ddr() { return impl_->ddr; }
uint8_t OrbPatchRtl::Write32(uint32_t offset, uint32_t value) { return impl_->Write32(offset, value); }
uint8_t OrbPatchRtl::Read32(uint32_t offset, uint32_t* value) { return impl_->Read32(offset, value); }
uint32_t OrbPatchRtl::Read32(uint32_t offset) { return impl_->Read32(offset); }
OrbPatchRun OrbPatchRtl::Run(const OrbPatchArgs& args) { return impl_->Run(args); }
const std::vector<std::string>& OrbPatchRtl::violations() const { return impl_->violations; }

}  // namespace covis::test
