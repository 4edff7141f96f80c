#pragma once
// The harness shared by every PL top: the tops have the same PS-side ports (see hw/top/rtl/pl_loopback_top.sv),
// so one template steps any of them. Included only by the per-top translation units.

#include <chrono>
#include <memory>

#include <verilated.h>

#include "sim/pl/pl_twin.h"

namespace covis::sim {

template <typename Top>
class PlTwinImpl final : public PlTwin {
 public:
  PlTwinImpl(const PlTwinOptions& options, std::vector<TwinSlot> slots)
      : options_(options), slots_(std::move(slots)), ddr_(options.ddr) {
    context_ = std::make_unique<VerilatedContext>();
    top_ = std::make_unique<Top>(context_.get(), "pl");
    top_->cfg_len_width_i = static_cast<uint8_t>(options_.dma_length_bits);
    top_->fault_drop_tlast_i = 0;
    Reset(8);
  }
  ~PlTwinImpl() override { top_->final(); }

  const PlTwinOptions& options() const override { return options_; }
  const std::vector<TwinSlot>& slots() const override { return slots_; }
  DdrModel& ddr() override { return ddr_; }
  void SetDropTlast(bool drop) override { top_->fault_drop_tlast_i = drop ? 1 : 0; }
  uint32_t irq_lines() const override { return top_->irq_o; }

  void Reset(int cycles) override {
    Timer timer(this);
    ClearGp0();
    top_->rst_ni = 0;
    top_->clk_i = 0;
    top_->eval();
    ddr_.Reset();
    for (int i = 0; i < cycles; ++i) Tick();
    ddr_.Reset();
    ApplyDdr();
    top_->rst_ni = 1;
    top_->eval();
    Tick();
  }

  void Run(uint64_t cycles) override {
    Timer timer(this);
    for (uint64_t i = 0; i < cycles; ++i) Tick();
  }

  bool RunUntilIrq(uint32_t mask, uint64_t max_cycles) override {
    Timer timer(this);
    for (uint64_t i = 0; i < max_cycles; ++i) {
      if (top_->irq_o & mask) return true;
      Tick();
    }
    return (top_->irq_o & mask) != 0;
  }

  AxiResp Write32(uint32_t address, uint32_t value, uint64_t timeout_cycles) override {
    Timer timer(this);
    top_->gp0_awaddr_i = address;
    top_->gp0_awvalid_i = 1;
    top_->gp0_wdata_i = value;
    top_->gp0_wstrb_i = 0xF;
    top_->gp0_wvalid_i = 1;
    top_->gp0_bready_i = 1;
    top_->eval();
    for (uint64_t i = 0; i < timeout_cycles; ++i) {
      const bool aw = top_->gp0_awvalid_i && top_->gp0_awready_o;
      const bool w = top_->gp0_wvalid_i && top_->gp0_wready_o;
      const bool b = top_->gp0_bvalid_o && top_->gp0_bready_i;
      const auto resp = static_cast<AxiResp>(top_->gp0_bresp_o & 3);
      Tick();
      // The handshakes above are those of the edge just taken; drop what was accepted for the next cycle.
      if (aw) top_->gp0_awvalid_i = 0;
      if (w) top_->gp0_wvalid_i = 0;
      if (b) top_->gp0_bready_i = 0;
      if (aw || w || b) top_->eval();
      if (b) return resp;
    }
    ClearGp0();
    return AxiResp::kTimeout;
  }

  AxiResp Read32(uint32_t address, uint32_t* value, uint64_t timeout_cycles) override {
    Timer timer(this);
    top_->gp0_araddr_i = address;
    top_->gp0_arvalid_i = 1;
    top_->gp0_rready_i = 1;
    top_->eval();
    for (uint64_t i = 0; i < timeout_cycles; ++i) {
      const bool ar = top_->gp0_arvalid_i && top_->gp0_arready_o;
      const bool r = top_->gp0_rvalid_o && top_->gp0_rready_i;
      const auto resp = static_cast<AxiResp>(top_->gp0_rresp_o & 3);
      if (r) *value = top_->gp0_rdata_o;
      Tick();
      if (ar) top_->gp0_arvalid_i = 0;
      if (r) top_->gp0_rready_i = 0;
      if (ar || r) top_->eval();
      if (r) return resp;
    }
    ClearGp0();
    return AxiResp::kTimeout;
  }

 private:
  // Accumulates wall time of the outermost call only.
  struct Timer {
    explicit Timer(PlTwinImpl* twin) : twin_(twin), outer_(twin->depth_++ == 0) {
      if (outer_) start_ = std::chrono::steady_clock::now();
    }
    ~Timer() {
      if (outer_) {
        twin_->wall_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      }
      --twin_->depth_;
    }
    PlTwinImpl* twin_;
    bool outer_;
    std::chrono::steady_clock::time_point start_;
  };

  void ClearGp0() {
    top_->gp0_awvalid_i = 0;
    top_->gp0_wvalid_i = 0;
    top_->gp0_bready_i = 0;
    top_->gp0_arvalid_i = 0;
    top_->gp0_rready_i = 0;
  }

  void ApplyDdr() {
    const AxiSlaveOut& o = ddr_.out();
    top_->hp0_arready_i = o.arready;
    top_->hp0_rdata_i = o.rdata;
    top_->hp0_rresp_i = o.rresp;
    top_->hp0_rlast_i = o.rlast;
    top_->hp0_rvalid_i = o.rvalid;
    top_->hp0_awready_i = o.awready;
    top_->hp0_wready_i = o.wready;
    top_->hp0_bresp_i = o.bresp;
    top_->hp0_bvalid_i = o.bvalid;
  }

  // One fabric cycle. Both sides sample the pre-edge signals; new inputs are applied after the edge.
  void Tick() {
    AxiMasterOut m;
    m.araddr = top_->hp0_araddr_o;
    m.arlen = top_->hp0_arlen_o;
    m.arvalid = top_->hp0_arvalid_o;
    m.rready = top_->hp0_rready_o;
    m.awaddr = top_->hp0_awaddr_o;
    m.awlen = top_->hp0_awlen_o;
    m.awvalid = top_->hp0_awvalid_o;
    m.wdata = top_->hp0_wdata_o;
    m.wstrb = top_->hp0_wstrb_o;
    m.wlast = top_->hp0_wlast_o;
    m.wvalid = top_->hp0_wvalid_o;
    m.bready = top_->hp0_bready_o;
    ddr_.Step(m);
    top_->clk_i = 1;
    top_->eval();
    ApplyDdr();
    top_->clk_i = 0;
    top_->eval();
    ++cycles_;
  }

  PlTwinOptions options_;
  std::vector<TwinSlot> slots_;
  DdrModel ddr_;
  std::unique_ptr<VerilatedContext> context_;
  std::unique_ptr<Top> top_;
  int depth_ = 0;
};

}  // namespace covis::sim
