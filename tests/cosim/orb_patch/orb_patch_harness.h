#pragma once
// Test harness for the orb_patch_accel RTL alone: the Verilated IP with its AXI4 master on sim::DdrModel and its
// AXI4-Lite port driven from here, plus seeded random back-pressure on all five master channels and an AXI
// protocol checker (burst length, 4 KiB boundary, alignment, WLAST placement). The PL twin (hw/top, sim/pl) puts
// the same IP behind the crossbar and arbiter; this harness tests the IP's own contract.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/pl/ddr_model.h"

namespace covis::test {

struct OrbPatchRtlOptions {
  sim::DdrOptions ddr;
  uint64_t seed = 1;
  // Per channel and cycle, the probability that the handshake is hidden from both sides (AR, R, AW, W, B): the
  // IP sees READY (or VALID) low and the memory sees VALID (or READY) low. 0 = the memory's own timing only.
  double stall_probability = 0.0;
  uint64_t timeout_cycles = 20'000'000;  // per run; exceeded -> covis::DeviceError
};

struct OrbPatchArgs {
  uint32_t mode = 0;
  uint32_t level_addr = 0, level_stride = 0;
  uint32_t blur_addr = 0, blur_stride = 0;
  uint32_t width = 0, height = 0;
  uint32_t kp_addr = 0, kp_count = 0;
  uint32_t out_addr = 0;
};

struct OrbPatchRun {
  uint32_t status = 0;
  uint32_t cycles = 0;        // the IP's CYCLES register
  uint64_t sim_cycles = 0;    // harness clock cycles from start write to done
  uint64_t bytes_read = 0;    // DDR traffic of this run
  uint64_t bytes_written = 0;
  uint64_t read_bursts = 0, write_bursts = 0;
  bool interrupt = false;     // the interrupt line was high at done (GIE and IER done set by Run)
};

class OrbPatchRtl {
 public:
  explicit OrbPatchRtl(const OrbPatchRtlOptions& options);
  ~OrbPatchRtl();
  OrbPatchRtl(const OrbPatchRtl&) = delete;
  OrbPatchRtl& operator=(const OrbPatchRtl&) = delete;

  sim::DdrModel& ddr();

  // AXI4-Lite accesses; return the response (0 OKAY, 2 SLVERR). DeviceError when the port does not answer.
  uint8_t Write32(uint32_t offset, uint32_t value);
  uint8_t Read32(uint32_t offset, uint32_t* value);
  uint32_t Read32(uint32_t offset);  // DeviceError on a non-OKAY response

  // Programs the arguments, enables the done interrupt, starts and waits for ap_done (timeout -> DeviceError),
  // then reads STATUS and CYCLES. Protocol violations seen during the run throw DeviceError naming them.
  OrbPatchRun Run(const OrbPatchArgs& args);

  // Every AXI protocol violation seen so far (empty = clean).
  const std::vector<std::string>& violations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace covis::test
