#pragma once
// The DDR behind one Zynq HP port, as the twin's AXI slave: a byte array at a bus address with a fixed access
// latency and a bandwidth budget. Default: 64-bit port at 8 bytes per fabric cycle (1.2 GB/s at 150 MHz), read
// data 24 cycles after the address (a PS7 HP read round trip is of that order). It is stepped once per cycle by
// the harness and allocates nothing per cycle.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/pl/twin_options.h"

namespace covis::sim {



// Fault injection for tests: the memory controller stops answering, or answers an address range with SLVERR.
struct DdrFaults {
  bool hang_reads = false;   // no R beat is ever returned
  bool hang_writes = false;  // no B response is ever returned
  uint64_t slverr_begin = 0, slverr_end = 0;  // [begin, end) answers SLVERR
  uint64_t write_xor = 0;    // every written word is XORed with this (silent data corruption)
};

// Signals of the HP port as the PL drives them (sampled before the clock edge).
struct AxiMasterOut {
  uint32_t araddr = 0;
  uint8_t arlen = 0;
  bool arvalid = false;
  bool rready = false;
  uint32_t awaddr = 0;
  uint8_t awlen = 0;
  bool awvalid = false;
  uint64_t wdata = 0;
  uint8_t wstrb = 0;
  bool wlast = false;
  bool wvalid = false;
  bool bready = false;
};

// Signals the DDR model drives back.
struct AxiSlaveOut {
  bool arready = false;
  uint64_t rdata = 0;
  uint8_t rresp = 0;
  bool rlast = false;
  bool rvalid = false;
  bool awready = false;
  bool wready = false;
  uint8_t bresp = 0;
  bool bvalid = false;
};

class DdrModel {
 public:
  explicit DdrModel(const DdrOptions& options);

  // One clock edge: completes the handshakes visible in `in` against the current outputs, then computes the
  // outputs for the next cycle.
  void Step(const AxiMasterOut& in);
  const AxiSlaveOut& out() const { return out_; }

  // Drops every burst in flight (PL reset). Memory contents and faults are kept.
  void Reset();

  DdrFaults& faults() { return faults_; }
  // The random faults (DdrOptions::fault_*) injected so far.
  struct Injected {
    uint64_t slverr = 0, decerr = 0, hang = 0;
    uint64_t total() const { return slverr + decerr + hang; }
  };
  const Injected& injected() const { return injected_; }
  const DdrOptions& options() const { return options_; }

  // CPU-side access (the cache sync of a DMA buffer); InputError outside the memory.
  void Write(uint64_t address, const uint8_t* data, size_t bytes);
  void Read(uint64_t address, uint8_t* data, size_t bytes) const;

  uint64_t bytes_read() const { return bytes_read_; }
  uint64_t bytes_written() const { return bytes_written_; }

 private:
  struct Burst {
    uint64_t address = 0;
    int beats_left = 0;
    uint64_t ready_cycle = 0;
    uint8_t resp = 0;
  };
  // A fixed ring so that the per-cycle path never allocates.
  struct Ring {
    std::vector<Burst> slots;
    size_t head = 0, count = 0;
    bool full() const { return count == slots.size(); }
    Burst& front() { return slots[head]; }
    void push(const Burst& b) { slots[(head + count++) % slots.size()] = b; }
    void pop() { head = (head + 1) % slots.size(); --count; }
    void clear() { head = count = 0; }
  };

  uint8_t ResponseFor(uint64_t address, int beats) const;
  // True with probability `threshold` / 2^64 (xorshift64*; one draw per call).
  bool Stall(uint64_t threshold);
  // The response of an accepted burst after the random faults; `hang` is set when the port stops answering.
  uint8_t InjectFault(uint8_t resp, bool* hang);

  DdrOptions options_;
  DdrFaults faults_;
  std::vector<uint8_t> memory_;
  AxiSlaveOut out_;
  uint64_t cycle_ = 0;
  double tokens_ = 0.0;
  Ring reads_, writes_, responses_;
  uint64_t bytes_read_ = 0, bytes_written_ = 0;
  uint64_t rng_ = 1;
  uint64_t stall_threshold_[5] = {0, 0, 0, 0, 0};  // AR, R, AW, W, B as fractions of 2^64
  uint64_t stall_cycles_[5] = {0, 0, 0, 0, 0};
  // Random faults: their own generator, so that enabling them leaves the stall pattern as it was.
  uint64_t fault_rng_ = 1;
  uint64_t fault_threshold_[3] = {0, 0, 0};  // SLVERR, DECERR, hang as fractions of 2^64
  bool random_hang_reads_ = false, random_hang_writes_ = false;  // cleared by Reset()
  Injected injected_;
 public:
  // Cycles in which each channel was held back by the random stalls (AR, R, AW, W, B), for test reports.
  uint64_t stall_cycles(int channel) const { return stall_cycles_[channel]; }
};

}  // namespace covis::sim
