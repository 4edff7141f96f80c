#include "sim/fast/fast_twin.h"

#include <cmath>
#include <random>

// Verilator's runtime headers are not -Wextra clean; the warnings are theirs, not ours.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <verilated.h>
#ifdef COVIS_SIM_TRACE
#include <verilated_fst_c.h>
#endif

#include "Vfast_accel.h"
#pragma GCC diagnostic pop
#include "drivers/device/errors.h"
#include "drivers/device/hex.h"
#include "regs/fast_regs.h"
#include "sim/common/hls_control_master.h"
#include "sim/fast/fast_frame.h"

namespace covis::sim {

namespace regs = covis::regs::fast;

void TwinOptions::Check() const {
  if (!(valid_gap >= 0.0 && valid_gap < 1.0)) {
    throw InputError("TwinOptions.valid_gap must be in [0, 1), got " + std::to_string(valid_gap));
  }
  if (!(backpressure >= 0.0 && backpressure < 1.0)) {
    throw InputError("TwinOptions.backpressure must be in [0, 1), got " + std::to_string(backpressure));
  }
  if (poll_period == 0) throw InputError("TwinOptions.poll_period must be at least 1");
#ifndef COVIS_SIM_TRACE
  if (!trace_path.empty()) {
    throw InputError("TwinOptions.trace_path '" + trace_path +
                     "': this build has no tracing; configure with -DCOVIS_SIM_TRACE=ON");
  }
#endif
}

struct FastTwin::Impl {
  TwinOptions options;
  VerilatedContext context;
  std::unique_ptr<Vfast_accel> top;
#ifdef COVIS_SIM_TRACE
  std::unique_ptr<VerilatedFstC> trace;
#endif
  uint64_t cycle = 0;
  std::mt19937_64 rng;

  explicit Impl(const TwinOptions& o) : options(o), rng(o.seed) {
    options.Check();
#ifdef COVIS_SIM_TRACE
    if (!options.trace_path.empty()) context.traceEverOn(true);
#endif
    top = std::make_unique<Vfast_accel>(&context, "fast_accel");
#ifdef COVIS_SIM_TRACE
    if (!options.trace_path.empty()) {
      trace = std::make_unique<VerilatedFstC>();
      top->trace(trace.get(), 99);
      trace->open(options.trace_path.c_str());
    }
#endif
    IdleInputs();
    top->ap_rst_n = 0;
    for (int i = 0; i < 4; ++i) Step();
    top->ap_rst_n = 1;
    for (int i = 0; i < 2; ++i) Step();
  }

  ~Impl() {
#ifdef COVIS_SIM_TRACE
    if (trace) trace->close();
#endif
    top->final();
  }

  bool Chance(double p) { return p > 0.0 && static_cast<double>(rng() >> 11) * 0x1.0p-53 < p; }

  void IdleInputs() {
    IdleControlPort(*top);
    top->s_axi_control_AWADDR = 0;
    top->s_axi_control_ARADDR = 0;
    top->s_axi_control_WDATA = 0;
    top->s_axi_control_WSTRB = 0;
    top->src_TVALID = 0;
    top->src_TDATA = 0;
    top->src_TUSER = 0;
    top->src_TLAST = 0;
    top->src_TKEEP = 1;
    top->src_TSTRB = 1;
    top->corners_TREADY = 0;
  }

  // The low phase: inputs were set by the caller; after this, outputs show what the coming edge will see.
  void Settle() {
    top->ap_clk = 0;
    top->eval();
#ifdef COVIS_SIM_TRACE
    if (trace) trace->dump(context.time());
#endif
    context.timeInc(1);
  }
  void Edge() {
    top->ap_clk = 1;
    top->eval();
#ifdef COVIS_SIM_TRACE
    if (trace) trace->dump(context.time());
#endif
    context.timeInc(1);
    ++cycle;
  }
  void Step() {
    Settle();
    Edge();
  }

  // Bounded register transactions: an AXI slave that never answers is a device fault, not a hang.
  static constexpr int kBusTimeout = 1000;

  uint32_t Read(uint32_t offset, uint32_t* resp) {
    top->s_axi_control_ARADDR = offset;
    top->s_axi_control_ARVALID = 1;
    top->s_axi_control_RREADY = 0;
    for (int i = 0;; ++i) {
      if (i == kBusTimeout) throw DeviceError("fast twin: AXI4-Lite read of " + Hex(offset, 1) + " got no ARREADY");
      Settle();
      const bool fire = top->s_axi_control_ARREADY;
      Edge();
      if (fire) break;
    }
    top->s_axi_control_ARVALID = 0;
    top->s_axi_control_RREADY = 1;
    for (int i = 0;; ++i) {
      if (i == kBusTimeout) throw DeviceError("fast twin: AXI4-Lite read of " + Hex(offset, 1) + " got no RVALID");
      Settle();
      if (top->s_axi_control_RVALID) {
        const uint32_t data = top->s_axi_control_RDATA;
        if (resp) *resp = top->s_axi_control_RRESP;
        Edge();
        top->s_axi_control_RREADY = 0;
        return data;
      }
      Edge();
    }
  }

  void Write(uint32_t offset, uint32_t value, uint32_t strobe, uint32_t* resp) {
    top->s_axi_control_AWADDR = offset;
    top->s_axi_control_AWVALID = 1;
    top->s_axi_control_WDATA = value;
    top->s_axi_control_WSTRB = strobe;
    top->s_axi_control_WVALID = 1;
    top->s_axi_control_BREADY = 0;
    for (int i = 0; top->s_axi_control_AWVALID || top->s_axi_control_WVALID; ++i) {
      if (i == kBusTimeout) throw DeviceError("fast twin: AXI4-Lite write of " + Hex(offset, 1) + " not accepted");
      Settle();
      const bool aw = top->s_axi_control_AWVALID && top->s_axi_control_AWREADY;
      const bool w = top->s_axi_control_WVALID && top->s_axi_control_WREADY;
      Edge();
      if (aw) top->s_axi_control_AWVALID = 0;
      if (w) top->s_axi_control_WVALID = 0;
    }
    top->s_axi_control_BREADY = 1;
    for (int i = 0;; ++i) {
      if (i == kBusTimeout) throw DeviceError("fast twin: AXI4-Lite write of " + Hex(offset, 1) + " got no BVALID");
      Settle();
      if (top->s_axi_control_BVALID) {
        if (resp) *resp = top->s_axi_control_BRESP;
        Edge();
        top->s_axi_control_BREADY = 0;
        return;
      }
      Edge();
    }
  }
};

FastTwin::FastTwin(const TwinOptions& options) : impl_(std::make_unique<Impl>(options)) {}
FastTwin::~FastTwin() = default;

uint32_t FastTwin::ReadRegister(uint32_t offset, uint32_t* resp) { return impl_->Read(offset, resp); }
void FastTwin::WriteRegister(uint32_t offset, uint32_t value, uint32_t strobe, uint32_t* resp) {
  impl_->Write(offset, value, strobe, resp);
}
bool FastTwin::Interrupt() const { return impl_->top->__SYM__interrupt != 0; }
uint64_t FastTwin::Cycle() const { return impl_->cycle; }

uint32_t FastTwin::CheckIdentity() {
  const uint32_t id = ReadRegister(regs::kId);
  if (id != regs::kIdValue) {
    throw DeviceError("fast twin: ID register reads " + Hex(id, 1) + ", expected " + Hex(regs::kIdValue, 1));
  }
  const uint32_t version = ReadRegister(regs::kVersion);
  if ((version >> 16) != regs::kVersionMajor) {
    throw DeviceError("fast twin: VERSION " + Hex(version, 1) + " has another major than " + Hex(regs::kVersionValue, 1));
  }
  return ReadRegister(regs::kMaxWidth);
}

TwinResult FastTwin::Run(const std::vector<drivers::FastPixel>& beats, uint32_t width, uint32_t height,
                         uint32_t threshold) {
  Impl& m = *impl_;
  auto* top = m.top.get();
  const TwinOptions& o = m.options;

  if (!(ReadRegister(regs::kCtrl) & regs::kCtrlIdle)) throw DeviceError("fast twin: core not idle before start");
  WriteRegister(regs::kWidth, width);
  WriteRegister(regs::kHeight, height);
  WriteRegister(regs::kThreshold, threshold);
  WriteRegister(regs::kGie, 1);
  WriteRegister(regs::kIer, regs::kIrqDone);
  WriteRegister(regs::kCtrl, regs::kCtrlStart);
  const uint64_t start = m.cycle;

  uint64_t timeout = o.timeout_cycles;
  if (timeout == 0) {
    const double raster = static_cast<double>(beats.size()) + 2.0 * std::min<uint32_t>(width, 1u << 16) + 1000.0;
    timeout = static_cast<uint64_t>(8.0 * raster / ((1.0 - o.valid_gap) * (1.0 - o.backpressure))) + 100000;
  }

  TwinResult result;
  drivers::FastCornerDecoder decoder;
  size_t next = 0;
  bool presenting = false;
  enum class Poll { kIdle, kAddress, kData } poll = Poll::kIdle;
  uint64_t next_poll = start + o.poll_period;
  bool done = false;
  uint64_t done_cycle = 0;

  while (!done || poll != Poll::kIdle) {
    if (m.cycle - start > timeout) {
      throw DeviceError("fast twin: no ap_done within " + std::to_string(timeout) + " cycles (" +
                        std::to_string(next) + " of " + std::to_string(beats.size()) + " pixels taken, " +
                        std::to_string(decoder.corners().size()) + " records out)");
    }
    // Pixel source: a beat once presented stays until taken (AXI4-Stream rule); gaps only between beats.
    if (!presenting && next < beats.size() && !done) presenting = !m.Chance(o.valid_gap);
    top->src_TVALID = presenting;
    if (presenting) {
      top->src_TDATA = beats[next].data;
      top->src_TUSER = beats[next].user;
      top->src_TLAST = beats[next].last;
    }
    top->corners_TREADY = !m.Chance(o.backpressure);
    // Background CTRL poll, the way a driver without interrupts would wait.
    if (poll == Poll::kIdle && !done && m.cycle >= next_poll) {
      poll = Poll::kAddress;
      top->s_axi_control_ARADDR = regs::kCtrl;
      top->s_axi_control_ARVALID = 1;
    }
    top->s_axi_control_RREADY = poll == Poll::kData;

    m.Settle();
    const bool src_fire = top->src_TVALID && top->src_TREADY;
    const bool out_fire = top->corners_TVALID && top->corners_TREADY;
    const uint32_t out_data = top->corners_TDATA;
    const bool out_last = top->corners_TLAST;
    const bool ar_fire = poll == Poll::kAddress && top->s_axi_control_ARREADY;
    const bool r_fire = poll == Poll::kData && top->s_axi_control_RVALID;
    const uint32_t r_data = top->s_axi_control_RDATA;
    m.Edge();

    if (src_fire) {
      ++next;
      presenting = false;
    }
    if (out_fire) decoder.Push(out_data, out_last);
    if (ar_fire) {
      top->s_axi_control_ARVALID = 0;
      poll = Poll::kData;
    }
    if (r_fire) {
      if (r_data & regs::kCtrlDone) result.done_seen_by_poll = true;
      poll = Poll::kIdle;
      next_poll = m.cycle + o.poll_period;
    }
    // Verilator renames the port `interrupt` (a C++ word) to __SYM__interrupt.
    if (!done && top->__SYM__interrupt) {
      done = true;
      // The interrupt register is one cycle behind ap_done.
      done_cycle = m.cycle - 1;
    }
  }
  top->src_TVALID = 0;
  top->s_axi_control_RREADY = 0;

  // Nothing may follow the terminator: keep the sink open a little longer.
  top->corners_TREADY = 1;
  for (int i = 0; i < 32; ++i) {
    m.Settle();
    const bool out_fire = top->corners_TVALID;
    const uint32_t out_data = top->corners_TDATA;
    const bool out_last = top->corners_TLAST;
    m.Edge();
    if (out_fire) decoder.Push(out_data, out_last);
  }
  top->corners_TREADY = 0;

  if (ReadRegister(regs::kCtrl) & regs::kCtrlDone) result.done_seen_by_poll = true;
  if (!result.done_seen_by_poll) throw DeviceError("fast twin: interrupt raised but CTRL never showed ap_done");
  if (!(ReadRegister(regs::kCornerCountCtrl) & regs::kOutValid) ||
      !(ReadRegister(regs::kStatusCtrl) & regs::kOutValid)) {
    throw DeviceError("fast twin: corner_count/status not marked valid after ap_done");
  }
  result.corner_count = ReadRegister(regs::kCornerCount);
  result.status = ReadRegister(regs::kStatus);
  WriteRegister(regs::kIsr, regs::kIrqDone);  // toggle-on-write clears it
  if (Interrupt()) throw DeviceError("fast twin: interrupt still high after clearing ISR");

  result.cycles = done_cycle - start;
  result.pixels_consumed = next;
  result.corners = decoder.corners();
  result.terminated = decoder.terminated();
  result.stream_error = decoder.StreamError();
  return result;
}

TwinResult RunFastTwin(const cv::Mat& gray, uint32_t threshold, const TwinOptions& options) {
  const std::vector<drivers::FastPixel> beats = PackFrame(gray);  // InputError for empty / non-8-bit-grey
  FastTwin twin(options);
  const uint32_t max_width = twin.CheckIdentity();
  if (static_cast<uint32_t>(gray.cols) > max_width) {
    throw InputError("image is " + std::to_string(gray.cols) + " pixels wide; the FAST RTL (MAX_WIDTH) takes at most " +
                     std::to_string(max_width));
  }
  if (static_cast<uint32_t>(gray.rows) > drivers::kFastMaxHeight) {
    throw InputError("image is " + std::to_string(gray.rows) + " lines tall; the FAST RTL takes at most " +
                     std::to_string(drivers::kFastMaxHeight));
  }
  return twin.Run(beats, static_cast<uint32_t>(gray.cols), static_cast<uint32_t>(gray.rows), threshold);
}

}  // namespace covis::sim
