#pragma once
// The twin of the programmable logic: a Verilated PL top (hw/top/rtl) with the PS side modelled in C++: the
// M_AXI_GP0 register master, the DDR behind S_AXI_HP0 (ddr_model.h), the IRQ_F2P lines and the fabric clock.
// Time only advances when the caller runs it (a register access, a wait): every cycle is counted.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/pl/ddr_model.h"
#include "sim/pl/twin_options.h"

namespace covis::sim {

// One AXI4-Lite slave of the GP0 crossbar.
struct TwinSlot {
  std::string name;      // "fast_accel", "fast_dma", ...
  uint32_t base = 0;     // 0x4000_0000 + n * 0x1_0000
  uint32_t size = 0x1'0000;
  int irq = -1;          // IRQ_F2P bit, -1 = none
  // The compatible strings the board's overlay gives this slot (hw/top/deploy/covis_pl.json), so that the
  // drivers identify the twin's IPs as they identify the board's.
  std::vector<std::string> compatible;
};



enum class AxiResp : uint8_t { kOkay = 0, kExOkay = 1, kSlvErr = 2, kDecErr = 3, kTimeout = 4 };
const char* AxiRespName(AxiResp resp);

class PlTwin {
 public:
  virtual ~PlTwin() = default;
  virtual const PlTwinOptions& options() const = 0;
  virtual const std::vector<TwinSlot>& slots() const = 0;

  // Holds ap_rst_n / rst_ni low for `cycles` and drops every DDR burst in flight.
  virtual void Reset(int cycles = 8) = 0;
  virtual void Run(uint64_t cycles) = 0;
  // Runs until (irq_lines & mask) != 0 or `max_cycles` passed; true when an interrupt came.
  virtual bool RunUntilIrq(uint32_t mask, uint64_t max_cycles) = 0;
  virtual uint32_t irq_lines() const = 0;

  // One GP0 access; kTimeout when the slave does not answer within `timeout_cycles`.
  virtual AxiResp Write32(uint32_t address, uint32_t value, uint64_t timeout_cycles = 1000) = 0;
  virtual AxiResp Read32(uint32_t address, uint32_t* value, uint64_t timeout_cycles = 1000) = 0;

  virtual DdrModel& ddr() = 0;
  // Fault injection: the stream into the DMA's S2MM never carries TLAST.
  virtual void SetDropTlast(bool drop) = 0;

  uint64_t cycles() const { return cycles_; }
  double wall_seconds() const { return wall_seconds_; }

 protected:
  uint64_t cycles_ = 0;
  double wall_seconds_ = 0.0;
};

// The tops compiled into this build ("loopback" always; "fast" / "match" when that IP's RTL is present).
std::vector<std::string> AvailableTwinTops();
// InputError for an unknown top.
std::unique_ptr<PlTwin> CreatePlTwin(const PlTwinOptions& options);

}  // namespace covis::sim
