#include "sim/pl/ddr_model.h"

#include <algorithm>
#include <cstring>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"

namespace covis::sim {

namespace {
constexpr uint8_t kOkay = 0, kSlvErr = 2, kDecErr = 3;
}  // namespace

DdrModel::DdrModel(const DdrOptions& options) : options_(options) {
  options_.Check();
  memory_.assign(options_.size_bytes, 0);
  reads_.slots.resize(options_.max_outstanding);
  writes_.slots.resize(options_.max_outstanding);
  responses_.slots.resize(options_.max_outstanding);
  const double stalls[5] = {options_.stall_ar, options_.stall_r, options_.stall_aw, options_.stall_w,
                            options_.stall_b};
  for (int i = 0; i < 5; ++i) {
    // 2^64 * p, computed in long double so that p = 0 gives exactly 0 (never stalls).
    stall_threshold_[i] = static_cast<uint64_t>(static_cast<long double>(stalls[i]) * 18446744073709551616.0L);
  }
  rng_ = options_.stall_seed * 0x9E3779B97F4A7C15ull + 1;
  const double faults[3] = {options_.fault_slverr, options_.fault_decerr, options_.fault_hang};
  for (int i = 0; i < 3; ++i) {
    fault_threshold_[i] = static_cast<uint64_t>(static_cast<long double>(faults[i]) * 18446744073709551616.0L);
  }
  fault_rng_ = options_.fault_seed * 0xD1B54A32D192ED03ull + 7;
  Reset();
}

uint8_t DdrModel::InjectFault(uint8_t resp, bool* hang) {
  if (resp != kOkay || !options_.InjectsFaults()) return resp;
  fault_rng_ ^= fault_rng_ >> 12;
  fault_rng_ ^= fault_rng_ << 25;
  fault_rng_ ^= fault_rng_ >> 27;
  const uint64_t draw = fault_rng_ * 0x2545F4914F6CDD1Dull;
  // One draw split into three disjoint ranges (each probability is at most 0.5, their sum may reach 1.5: clamp).
  uint64_t edge = fault_threshold_[0];
  if (draw < edge) {
    ++injected_.slverr;
    return kSlvErr;
  }
  const uint64_t room = ~0ull - edge;
  edge += std::min<uint64_t>(fault_threshold_[1], room);
  if (draw < edge) {
    ++injected_.decerr;
    return kDecErr;
  }
  if (draw - edge < std::min<uint64_t>(fault_threshold_[2], ~0ull - edge)) {
    ++injected_.hang;
    *hang = true;
  }
  return resp;
}

bool DdrModel::Stall(uint64_t threshold) {
  if (threshold == 0) return false;
  rng_ ^= rng_ >> 12;
  rng_ ^= rng_ << 25;
  rng_ ^= rng_ >> 27;
  return rng_ * 0x2545F4914F6CDD1Dull < threshold;
}

void DdrModel::Reset() {
  reads_.clear();
  writes_.clear();
  responses_.clear();
  out_ = AxiSlaveOut{};
  out_.arready = true;
  out_.awready = true;
  tokens_ = 0.0;
  random_hang_reads_ = random_hang_writes_ = false;
}

uint8_t DdrModel::ResponseFor(uint64_t address, int beats) const {
  const uint64_t end = address + 8ull * beats;
  if (address < options_.base_address || end > options_.base_address + options_.size_bytes) return kDecErr;
  if (address < faults_.slverr_end && end > faults_.slverr_begin) return kSlvErr;
  return kOkay;
}

void DdrModel::Step(const AxiMasterOut& in) {
  ++cycle_;
  // A VALID shown in the cycle that just ended and not taken must be shown again (AXI: no withdrawal).
  const bool r_pending = out_.rvalid && !in.rready;
  const bool b_pending = out_.bvalid && !in.bready;
  // Handshakes of the edge that just happened, against the outputs the PL saw.
  if (in.arvalid && out_.arready) {
    const int beats = in.arlen + 1;
    reads_.push(Burst{in.araddr, beats, cycle_ + options_.read_latency_cycles,
                      InjectFault(ResponseFor(in.araddr, beats), &random_hang_reads_)});
  }
  if (out_.rvalid && in.rready) {
    Burst& b = reads_.front();
    b.address += 8;
    if (--b.beats_left == 0) reads_.pop();
    bytes_read_ += 8;
  }
  if (in.awvalid && out_.awready) {
    const int beats = in.awlen + 1;
    writes_.push(Burst{in.awaddr, beats, 0, InjectFault(ResponseFor(in.awaddr, beats), &random_hang_writes_)});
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
  const bool stall_ar = Stall(stall_threshold_[0]);
  const bool stall_r = !r_pending && Stall(stall_threshold_[1]);
  const bool stall_aw = Stall(stall_threshold_[2]);
  const bool stall_w = Stall(stall_threshold_[3]);
  const bool stall_b = !b_pending && Stall(stall_threshold_[4]);
  stall_cycles_[0] += stall_ar;
  stall_cycles_[1] += stall_r;
  stall_cycles_[2] += stall_aw;
  stall_cycles_[3] += stall_w;
  stall_cycles_[4] += stall_b;
  out_.arready = !reads_.full() && !stall_ar;
  out_.awready = !writes_.full() && !stall_aw;
  out_.rvalid = false;
  out_.wready = false;
  if (reads_.count != 0 && !faults_.hang_reads && !random_hang_reads_ && reads_.front().ready_cycle <= cycle_ &&
      (r_pending || (tokens_ >= 8.0 && !stall_r))) {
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
    if (!r_pending) tokens_ -= 8.0;  // a beat shown again was paid for when it was first shown
  }
  if (writes_.count != 0 && !responses_.full() && tokens_ >= 8.0 && !stall_w) {
    out_.wready = true;
    tokens_ -= 8.0;
  }
  out_.bvalid = responses_.count != 0 && !faults_.hang_writes && !random_hang_writes_ && responses_.front().ready_cycle <= cycle_ &&
                (b_pending || !stall_b);
  if (out_.bvalid) out_.bresp = responses_.front().resp;
}

void DdrModel::Write(uint64_t address, const uint8_t* data, size_t bytes) {
  if (address < options_.base_address || bytes > options_.size_bytes ||
      address - options_.base_address > options_.size_bytes - bytes) {
    throw InputError("DDR model write of " + std::to_string(bytes) + " bytes at " + Hex(address, 1) + " is outside " +
                     Hex(options_.base_address, 1) + "+" + Hex(options_.size_bytes, 1));
  }
  std::memcpy(&memory_[address - options_.base_address], data, bytes);
}

void DdrModel::Read(uint64_t address, uint8_t* data, size_t bytes) const {
  if (address < options_.base_address || bytes > options_.size_bytes ||
      address - options_.base_address > options_.size_bytes - bytes) {
    throw InputError("DDR model read of " + std::to_string(bytes) + " bytes at " + Hex(address, 1) + " is outside " +
                     Hex(options_.base_address, 1) + "+" + Hex(options_.size_bytes, 1));
  }
  std::memcpy(data, &memory_[address - options_.base_address], bytes);
}

}  // namespace covis::sim
