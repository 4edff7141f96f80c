#include "sim/pl/ddr_model.h"

#include <algorithm>
#include <cstring>

#include "sw/core/error.h"

namespace covis::sim {

namespace {
constexpr uint8_t kOkay = 0, kSlvErr = 2, kDecErr = 3;

std::string Hex(uint64_t v) {
  char text[32];
  std::snprintf(text, sizeof(text), "0x%llx", static_cast<unsigned long long>(v));
  return text;
}
}  // namespace

void DdrOptions::Check() const {
  if (size_bytes == 0 || size_bytes % 8 != 0 || size_bytes > (1ull << 31)) {
    throw InputError("DDR model size " + std::to_string(size_bytes) + " must be a non-zero multiple of 8, at most 2 GiB");
  }
  if (base_address % 8 != 0 || base_address + size_bytes > (1ull << 32)) {
    throw InputError("DDR model base address " + Hex(base_address) + " must be 8-aligned and the memory below 4 GiB");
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
}

DdrModel::DdrModel(const DdrOptions& options) : options_(options) {
  options_.Check();
  memory_.assign(options_.size_bytes, 0);
  reads_.slots.resize(options_.max_outstanding);
  writes_.slots.resize(options_.max_outstanding);
  responses_.slots.resize(options_.max_outstanding);
  Reset();
}

void DdrModel::Reset() {
  reads_.clear();
  writes_.clear();
  responses_.clear();
  out_ = AxiSlaveOut{};
  out_.arready = true;
  out_.awready = true;
  tokens_ = 0.0;
}

uint8_t DdrModel::ResponseFor(uint64_t address, int beats) const {
  const uint64_t end = address + 8ull * beats;
  if (address < options_.base_address || end > options_.base_address + options_.size_bytes) return kDecErr;
  if (address < faults_.slverr_end && end > faults_.slverr_begin) return kSlvErr;
  return kOkay;
}

void DdrModel::Step(const AxiMasterOut& in) {
  ++cycle_;
  // Handshakes of the edge that just happened, against the outputs the PL saw.
  if (in.arvalid && out_.arready) {
    const int beats = in.arlen + 1;
    reads_.push(Burst{in.araddr, beats, cycle_ + options_.read_latency_cycles, ResponseFor(in.araddr, beats)});
  }
  if (out_.rvalid && in.rready) {
    Burst& b = reads_.front();
    b.address += 8;
    if (--b.beats_left == 0) reads_.pop();
    bytes_read_ += 8;
  }
  if (in.awvalid && out_.awready) {
    const int beats = in.awlen + 1;
    writes_.push(Burst{in.awaddr, beats, 0, ResponseFor(in.awaddr, beats)});
  }
  if (in.wvalid && out_.wready) {
    Burst& b = writes_.front();
    if (b.resp == kOkay) {
      uint8_t* p = &memory_[b.address - options_.base_address];
      const uint64_t data = in.wdata ^ faults_.write_xor;
      for (int i = 0; i < 8; ++i) {
        if (in.wstrb & (1u << i)) p[i] = static_cast<uint8_t>(data >> (8 * i));
      }
    }
    b.address += 8;
    bytes_written_ += 8;
    // WLAST is the master's claim; the burst length from AW is what the slave counts.
    if (--b.beats_left == 0) {
      responses_.push(Burst{0, 0, cycle_ + options_.write_latency_cycles, b.resp});
      writes_.pop();
    }
  }
  if (out_.bvalid && in.bready) responses_.pop();

  // Outputs for the next cycle. One beat (read or write) costs 8 tokens; reads go first.
  tokens_ = std::min(tokens_ + options_.bytes_per_cycle, 16.0 + options_.bytes_per_cycle);
  out_.arready = !reads_.full();
  out_.awready = !writes_.full();
  out_.rvalid = false;
  out_.wready = false;
  if (reads_.count != 0 && !faults_.hang_reads && reads_.front().ready_cycle <= cycle_ && tokens_ >= 8.0) {
    const Burst& b = reads_.front();
    out_.rvalid = true;
    out_.rresp = b.resp;
    out_.rlast = b.beats_left == 1;
    if (b.resp == kOkay) {
      uint64_t word;
      std::memcpy(&word, &memory_[b.address - options_.base_address], 8);
      out_.rdata = word;
    } else {
      out_.rdata = 0;
    }
    tokens_ -= 8.0;
  }
  if (writes_.count != 0 && !responses_.full() && tokens_ >= 8.0) {
    out_.wready = true;
    tokens_ -= 8.0;
  }
  out_.bvalid = responses_.count != 0 && !faults_.hang_writes && responses_.front().ready_cycle <= cycle_;
  if (out_.bvalid) out_.bresp = responses_.front().resp;
}

void DdrModel::Write(uint64_t address, const uint8_t* data, size_t bytes) {
  if (address < options_.base_address || bytes > options_.size_bytes ||
      address - options_.base_address > options_.size_bytes - bytes) {
    throw InputError("DDR model write of " + std::to_string(bytes) + " bytes at " + Hex(address) + " is outside " +
                     Hex(options_.base_address) + "+" + Hex(options_.size_bytes));
  }
  std::memcpy(&memory_[address - options_.base_address], data, bytes);
}

void DdrModel::Read(uint64_t address, uint8_t* data, size_t bytes) const {
  if (address < options_.base_address || bytes > options_.size_bytes ||
      address - options_.base_address > options_.size_bytes - bytes) {
    throw InputError("DDR model read of " + std::to_string(bytes) + " bytes at " + Hex(address) + " is outside " +
                     Hex(options_.base_address) + "+" + Hex(options_.size_bytes));
  }
  std::memcpy(data, &memory_[address - options_.base_address], bytes);
}

}  // namespace covis::sim
