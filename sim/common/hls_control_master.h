#pragma once
// The PS side of an HLS-style `s_axi_control` port (AXI4-Lite, ap_ctrl_hs register block) on a Verilated top, for
// the harnesses that own the top's clock (sim/match's twin, the standalone orb_level / orb_patch RTL harnesses).
// One register access at a time, with AW, W and BREADY (or AR and RREADY) raised together, as the Zynq GP port
// issues them. `tick` advances the harness one clock (and steps whatever else the harness models, e.g. the DDR
// model on the IP's AXI master); the outputs are sampled after an eval() with this cycle's inputs, before the edge.
// A slave that does not answer within `timeout_cycles` is a device fault: DeviceError naming `who` and the offset.
#include <cstdint>
#include <string>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"

namespace covis::sim {

// Every control-port input low: no access in flight.
template <typename Top>
void IdleControlPort(Top& top) {
  top.s_axi_control_AWVALID = 0;
  top.s_axi_control_WVALID = 0;
  top.s_axi_control_BREADY = 0;
  top.s_axi_control_ARVALID = 0;
  top.s_axi_control_RREADY = 0;
}

// One 32-bit register write; returns BRESP (0 OKAY, 2 SLVERR, ...): what a refused write means is the caller's.
template <typename Top, typename Tick>
uint32_t ControlWrite(Top& top, Tick&& tick, uint32_t offset, uint32_t value, const std::string& who,
                      int timeout_cycles = 1000) {
  top.s_axi_control_AWADDR = offset;
  top.s_axi_control_AWVALID = 1;
  top.s_axi_control_WDATA = value;
  top.s_axi_control_WSTRB = 0xF;
  top.s_axi_control_WVALID = 1;
  top.s_axi_control_BREADY = 1;
  for (int i = 0; i < timeout_cycles; ++i) {
    top.eval();
    const bool aw = top.s_axi_control_AWVALID && top.s_axi_control_AWREADY;
    const bool w = top.s_axi_control_WVALID && top.s_axi_control_WREADY;
    const bool b = top.s_axi_control_BVALID && top.s_axi_control_BREADY;
    const uint32_t resp = top.s_axi_control_BRESP;
    tick();
    if (aw) top.s_axi_control_AWVALID = 0;
    if (w) top.s_axi_control_WVALID = 0;
    if (b) {
      top.s_axi_control_BREADY = 0;
      top.eval();
      return resp;
    }
  }
  IdleControlPort(top);
  throw DeviceError(who + ": AXI4-Lite write to " + Hex(offset, 1) + " not answered in " +
                    std::to_string(timeout_cycles) + " cycles");
}

// One 32-bit register read; returns RRESP and stores RDATA in *data.
template <typename Top, typename Tick>
uint32_t ControlRead(Top& top, Tick&& tick, uint32_t offset, uint32_t* data, const std::string& who,
                     int timeout_cycles = 1000) {
  top.s_axi_control_ARADDR = offset;
  top.s_axi_control_ARVALID = 1;
  top.s_axi_control_RREADY = 1;
  for (int i = 0; i < timeout_cycles; ++i) {
    top.eval();
    const bool ar = top.s_axi_control_ARVALID && top.s_axi_control_ARREADY;
    const bool r = top.s_axi_control_RVALID && top.s_axi_control_RREADY;
    const uint32_t resp = top.s_axi_control_RRESP;
    if (r) *data = top.s_axi_control_RDATA;
    tick();
    if (ar) top.s_axi_control_ARVALID = 0;
    if (r) {
      top.s_axi_control_RREADY = 0;
      top.eval();
      return resp;
    }
  }
  IdleControlPort(top);
  throw DeviceError(who + ": AXI4-Lite read of " + Hex(offset, 1) + " not answered in " +
                    std::to_string(timeout_cycles) + " cycles");
}

}  // namespace covis::sim
