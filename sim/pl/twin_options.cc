#include "sim/pl/twin_options.h"

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"

namespace covis::sim {

void DdrOptions::Check() const {
  if (size_bytes == 0 || size_bytes % 8 != 0 || size_bytes > (1ull << 31)) {
    throw InputError("DDR model size " + std::to_string(size_bytes) + " must be a non-zero multiple of 8, at most 2 GiB");
  }
  if (base_address % 8 != 0 || base_address + size_bytes > (1ull << 32)) {
    throw InputError("DDR model base address " + Hex(base_address, 1) + " must be 8-aligned and the memory below 4 GiB");
  }
  if (read_latency_cycles < 1 || read_latency_cycles > 100000) {
    throw InputError("DDR read latency " + std::to_string(read_latency_cycles) + " must be in 1..100000 cycles");
  }
  if (write_latency_cycles < 1 || write_latency_cycles > 100000) {
    throw InputError("DDR write latency " + std::to_string(write_latency_cycles) + " must be in 1..100000 cycles");
  }
  if (!(bytes_per_cycle >= 0.01 && bytes_per_cycle <= 64.0)) {
    throw InputError("DDR bandwidth " + std::to_string(bytes_per_cycle) + " bytes/cycle must be in 0.01..64");
  }
  if (max_outstanding < 1 || max_outstanding > 64) {
    throw InputError("DDR max outstanding bursts " + std::to_string(max_outstanding) + " must be in 1..64");
  }
  const double faults[3] = {fault_slverr, fault_decerr, fault_hang};
  const char* fault_names[3] = {"fault_slverr", "fault_decerr", "fault_hang"};
  for (int i = 0; i < 3; ++i) {
    if (!(faults[i] >= 0.0 && faults[i] <= 0.5)) {
      throw InputError(std::string("DDR ") + fault_names[i] + " probability " + std::to_string(faults[i]) +
                       " must be in 0..0.5 per burst");
    }
  }
  const double stalls[5] = {stall_ar, stall_r, stall_aw, stall_w, stall_b};
  const char* names[5] = {"stall_ar", "stall_r", "stall_aw", "stall_w", "stall_b"};
  for (int i = 0; i < 5; ++i) {
    if (!(stalls[i] >= 0.0 && stalls[i] <= 0.95)) {
      throw InputError(std::string("DDR ") + names[i] + " probability " + std::to_string(stalls[i]) +
                       " must be in 0..0.95");
    }
  }
}

void DdrOptions::SetAllStalls(double p, uint64_t seed) {
  stall_ar = stall_r = stall_aw = stall_w = stall_b = p;
  stall_seed = seed;
}

void PlTwinOptions::Check() const {
  if (!(clock_hz >= 1e6 && clock_hz <= 1e9)) {
    throw InputError("twin clock " + std::to_string(clock_hz) + " Hz must be in 1 MHz..1 GHz");
  }
  if (dma_length_bits < 8 || dma_length_bits > 26) {
    throw InputError("DMA length register width " + std::to_string(dma_length_bits) + " must be 8..26 bits (PG021)");
  }
  ddr.Check();
}

void SimOptions::Check() const {
  twin.Check();
  if (axi_timeout_cycles == 0 || axi_timeout_cycles > 1'000'000'000) {
    throw InputError("twin register timeout " + std::to_string(axi_timeout_cycles) + " must be 1..1e9 cycles");
  }
}

}  // namespace covis::sim
