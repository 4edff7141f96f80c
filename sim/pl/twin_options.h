#pragma once
// The twin's settings as plain data: which PL top, its clock, the DDR model behind the HP port, the register
// timeout. Kept apart from the Verilated models so that the accelerator options (sw/accel) carry them in every
// build, also in one without the twin (COVIS_WITH_TWIN=OFF), where asking for the twin is a clear error.

#include <cstdint>
#include <string>

namespace covis::sim {

struct DdrOptions {
  uint64_t base_address = 0x1000'0000;  // bus address of byte 0 (Zynq DDR starts at 0x0010_0000)
  uint64_t size_bytes = 64ull << 20;
  int read_latency_cycles = 24;         // AR accepted -> first R beat
  int write_latency_cycles = 12;        // WLAST accepted -> B
  double bytes_per_cycle = 8.0;         // shared by reads and writes; one 64-bit beat costs 8
  int max_outstanding = 8;              // bursts per direction the port accepts before stalling AR / AW

  // Seeded random back-pressure (all 0 = off): in each cycle the port withholds ARREADY, a new RVALID, AWREADY,
  // WREADY or a new BVALID with these probabilities (0..0.95). A VALID already shown stays until it is taken, as
  // AXI requires. The same seed gives the same stall pattern for the same traffic.
  double stall_ar = 0.0, stall_r = 0.0, stall_aw = 0.0, stall_w = 0.0, stall_b = 0.0;
  uint64_t stall_seed = 1;

  // Seeded random faults (all 0 = off), drawn once for each burst the port accepts: the burst is answered with
  // SLVERR or DECERR, or the port stops answering (no R beat, or no B response) until the PL reset. What a
  // fault-injection run of a pipeline survives; DdrModel::injected() counts them.
  double fault_slverr = 0.0, fault_decerr = 0.0, fault_hang = 0.0;
  uint64_t fault_seed = 1;
  bool InjectsFaults() const { return fault_slverr > 0 || fault_decerr > 0 || fault_hang > 0; }

  // Sets all five stall probabilities to p (the usual "random back-pressure on" of a test).
  void SetAllStalls(double p, uint64_t seed);

  // Throws InputError naming the field.
  void Check() const;
};

struct PlTwinOptions {
  std::string top = "fast";      // which PL top: "fast" (FAST + DMA + framer), "match" (matcher + DMA), "orb"
                                 // (orb_level + orb_patch on one HP port), "loopback"
  double clock_hz = 150e6;       // FCLK_CLK0; only converts cycles to fabric time
  int dma_length_bits = 23;      // width of the DMA length registers (PG021 c_sg_length_width, 8..26)
  DdrOptions ddr;

  // InputError naming the field. Whether `top` is compiled into this build is checked when the twin is made
  // (CreatePlTwin), so these options can be checked in a build without the twin.
  void Check() const;
};

// The twin as the device layer's backend (sim/device/sim_platform.h) takes it.
struct SimOptions {
  PlTwinOptions twin;
  uint64_t axi_timeout_cycles = 1000;  // a register access without a response within this is a DeviceError

  void Check() const;
};

}  // namespace covis::sim
