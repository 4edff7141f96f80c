#include "sim/match/match_twin.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

// Verilator's runtime headers are not -Wextra clean; they are not ours to fix.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#include <verilated.h>

#include "Vmatch_accel.h"
#pragma GCC diagnostic pop
#include "drivers/device/errors.h"
#include "drivers/device/hex.h"
#include "regs/match_regs.h"

namespace covis::sim {

namespace regs = covis::regs::match;
namespace records = drivers::match;
using records::ByteRows;
using records::Metric;
using records::NeighbourLists;


void MatchTwinOptions::Check() const {
  auto prob = [](double p, const char* name) {
    if (!(p >= 0.0 && p <= 0.95)) {
      throw InputError(std::string("MatchTwinOptions.") + name + " must be in [0, 0.95], got " + std::to_string(p));
    }
  };
  prob(src_gap_probability, "src_gap_probability");
  prob(knn_stall_probability, "knn_stall_probability");
  if (max_tile_rows < 0) throw InputError("MatchTwinOptions.max_tile_rows must be >= 0, got " + std::to_string(max_tile_rows));
  if (!(clock_hz > 0.0) || !std::isfinite(clock_hz)) {
    throw InputError("MatchTwinOptions.clock_hz must be positive, got " + std::to_string(clock_hz));
  }
}

struct MatchTwin::Impl {
  MatchTwinOptions options;
  std::unique_ptr<VerilatedContext> context;
  std::unique_ptr<Vmatch_accel> top;
  std::mt19937_64 rng;
  std::uniform_real_distribution<double> uniform{0.0, 1.0};
  uint64_t cycles = 0;
  MatchTwinInfo info;

  explicit Impl(const MatchTwinOptions& o) : options(o), rng(o.seed) {
    context = std::make_unique<VerilatedContext>();
    top = std::make_unique<Vmatch_accel>(context.get(), "match_accel");
    top->ap_clk = 0;
    top->ap_rst_n = 0;
    IdleInputs();
    for (int i = 0; i < 8; ++i) Tick();
    top->ap_rst_n = 1;
    Tick();
  }
  ~Impl() { top->final(); }

  // Verilator renames the `interrupt` port (a C++ keyword in some compilers).
  bool Irq() const { return top->__SYM__interrupt != 0; }

  void IdleInputs() {
    top->s_axi_control_AWVALID = 0;
    top->s_axi_control_WVALID = 0;
    top->s_axi_control_BREADY = 0;
    top->s_axi_control_ARVALID = 0;
    top->s_axi_control_RREADY = 0;
    top->src_TVALID = 0;
    top->src_TLAST = 0;
    top->src_TUSER = 0;
    top->knn_TREADY = 0;
  }

  // One clock: inputs are already set and outputs sampled by the caller; rising edge, then falling edge.
  void Tick() {
    top->ap_clk = 1;
    top->eval();
    top->ap_clk = 0;
    top->eval();
    ++cycles;
  }

  void Write(uint32_t offset, uint32_t value) {
    top->s_axi_control_AWADDR = offset;
    top->s_axi_control_WDATA = value;
    top->s_axi_control_WSTRB = 0xF;
    top->s_axi_control_AWVALID = 1;
    top->s_axi_control_WVALID = 1;
    top->s_axi_control_BREADY = 1;
    bool aw_done = false, w_done = false;
    for (int c = 0; c < 1000; ++c) {
      top->eval();
      const bool aw_fire = top->s_axi_control_AWVALID && top->s_axi_control_AWREADY;
      const bool w_fire = top->s_axi_control_WVALID && top->s_axi_control_WREADY;
      const bool b_fire = top->s_axi_control_BVALID && top->s_axi_control_BREADY;
      const uint32_t bresp = top->s_axi_control_BRESP;
      Tick();
      if (aw_fire) { aw_done = true; top->s_axi_control_AWVALID = 0; }
      if (w_fire) { w_done = true; top->s_axi_control_WVALID = 0; }
      if (b_fire && aw_done && w_done) {
        top->s_axi_control_BREADY = 0;
        if (bresp != 0) throw DeviceError("match twin: write to " + Hex(offset) + " answered BRESP " + std::to_string(bresp));
        return;
      }
    }
    IdleInputs();
    throw DeviceError("match twin: write to " + Hex(offset) + " not answered within 1000 cycles");
  }

  uint32_t Read(uint32_t offset) {
    top->s_axi_control_ARADDR = offset;
    top->s_axi_control_ARVALID = 1;
    top->s_axi_control_RREADY = 1;
    bool ar_done = false;
    for (int c = 0; c < 1000; ++c) {
      top->eval();
      const bool ar_fire = top->s_axi_control_ARVALID && top->s_axi_control_ARREADY;
      const bool r_fire = top->s_axi_control_RVALID && top->s_axi_control_RREADY;
      const uint32_t data = top->s_axi_control_RDATA;
      const uint32_t rresp = top->s_axi_control_RRESP;
      Tick();
      if (ar_fire) { ar_done = true; top->s_axi_control_ARVALID = 0; }
      if (r_fire && (ar_done || ar_fire)) {
        top->s_axi_control_RREADY = 0;
        if (rresp != 0) throw DeviceError("match twin: read of " + Hex(offset) + " answered RRESP " + std::to_string(rresp));
        return data;
      }
    }
    IdleInputs();
    throw DeviceError("match twin: read of " + Hex(offset) + " not answered within 1000 cycles");
  }

  RawRun Raw(uint32_t n_train, uint32_t n_query, uint32_t k, uint32_t metric, uint32_t dims, uint32_t base,
             uint32_t flags, const std::vector<uint64_t>& src, uint64_t timeout) {
    Write(regs::kNTrain, n_train);
    Write(regs::kNQuery, n_query);
    Write(regs::kK, k);
    Write(regs::kMetric, metric);
    Write(regs::kDims, dims);
    Write(regs::kTrainBase, base);
    Write(regs::kFlags, flags);
    Write(regs::kGie, 1);
    Write(regs::kIer, regs::kIrqDone);
    Write(regs::kCtrl, regs::kCtrlStart);

    // Stream both AXI4-Stream ports until the done interrupt, bounded by `timeout` cycles.
    RawRun run;
    size_t next = 0;
    bool valid = false;
    const uint64_t start = cycles;
    while (!Irq()) {
      if (cycles - start > timeout) {
        IdleInputs();
        throw DeviceError("match twin: no done interrupt within " + std::to_string(timeout) + " cycles (" +
                          std::to_string(next) + " of " + std::to_string(src.size()) + " input beats taken, " +
                          std::to_string(run.out.size()) + " result beats out)");
      }
      // TVALID may only drop after a transfer, so a gap is drawn only while no beat is offered.
      if (!valid && next < src.size()) valid = uniform(rng) >= options.src_gap_probability;
      top->src_TVALID = valid;
      top->src_TDATA = valid ? src[next] : 0;
      top->src_TLAST = valid && next + 1 == src.size();
      top->knn_TREADY = uniform(rng) >= options.knn_stall_probability;
      top->eval();
      const bool in_fire = top->src_TVALID && top->src_TREADY;
      const bool out_fire = top->knn_TVALID && top->knn_TREADY;
      const uint64_t out_data = top->knn_TDATA;
      Tick();
      if (in_fire) {
        ++next;
        valid = false;
      }
      if (out_fire) run.out.push_back(out_data);
    }
    top->src_TVALID = 0;
    top->src_TLAST = 0;
    top->knn_TREADY = 0;
    run.consumed = next;
    const uint32_t ctrl = Read(regs::kCtrl);
    if (!(ctrl & regs::kCtrlDone)) throw DeviceError("match twin: interrupt without ap_done (CTRL " + Hex(ctrl) + ")");
    Write(regs::kIsr, regs::kIrqDone);
    run.status = Read(regs::kStatus);
    run.core_cycles = Read(regs::kCycles);
    return run;
  }
};

MatchTwin::MatchTwin(const MatchTwinOptions& options) {
  options.Check();
  impl_ = std::make_unique<Impl>(options);
  MatchTwinInfo& i = impl_->info;
  i.id = impl_->Read(regs::kId);
  i.version = impl_->Read(regs::kVersion);
  if (i.id != regs::kIdValue || (i.version >> 16) != regs::kVersionMajor) {
    throw DeviceError("match twin: ID " + Hex(i.id) + " / VERSION " + Hex(i.version) + " is not match_accel " +
                      Hex(regs::kIdValue) + " major " + std::to_string(regs::kVersionMajor));
  }
  i.lanes = impl_->Read(regs::kLanes);
  i.train_words = impl_->Read(regs::kTrainWords);
  i.l2_lanes = impl_->Read(regs::kL2Lanes);
}

MatchTwin::~MatchTwin() = default;

const MatchTwinInfo& MatchTwin::info() const { return impl_->info; }
uint64_t MatchTwin::cycles() const { return impl_->cycles; }
uint32_t MatchTwin::ReadRegister(uint32_t offset) { return impl_->Read(offset); }

MatchTwin::RawRun MatchTwin::RunRaw(uint32_t n_train, uint32_t n_query, uint32_t k, uint32_t metric, uint32_t dims,
                                    uint32_t train_base, uint32_t flags, const std::vector<uint64_t>& src,
                                    uint64_t timeout_cycles) {
  return impl_->Raw(n_train, n_query, k, metric, dims, train_base, flags, src, timeout_cycles);
}

MatchTwinRun MatchTwin::Run(Metric metric, const ByteRows& query, const ByteRows& train, int k) {
  const int dims = records::CheckSearch(metric, query, train, k, "match twin");
  MatchTwinRun out;
  out.result = NeighbourLists(k, query.rows);
  if (query.rows == 0 || train.rows == 0) return out;  // nothing to ask the IP (it refuses n = 0)

  const Impl& c = *impl_;
  int tile_rows = records::TileRows(metric, dims, static_cast<int>(c.info.train_words));
  if (c.options.max_tile_rows > 0) tile_rows = std::min(tile_rows, c.options.max_tile_rows);
  const int words = records::BeatsPerRow(metric, dims);
  const uint32_t metric_reg = static_cast<uint32_t>(metric);
  const uint64_t start_cycles = impl_->cycles;

  std::vector<uint64_t> src;
  for (int first = 0, tile = 0; first < train.rows; first += tile_rows, ++tile) {
    const int n = std::min(tile_rows, train.rows - first);
    src.clear();
    records::PackRows(train, metric, first, n, &src);
    records::PackRows(query, metric, 0, query.rows, &src);
    // Cycle model without overlap (docs/kernels/match.md; the IP overlaps loads and emits with the scan, so this
    // bounds it from above), with generous slack for gaps and stalls.
    const double lanes = metric == Metric::kHamming ? c.info.lanes : c.info.l2_lanes;
    const double batches = std::ceil(query.rows / lanes);
    const double steps = records::RowWords256(metric, dims);
    const double ideal = static_cast<double>(n) * words + query.rows * static_cast<double>(words) +
                         batches * (n * steps + 16.0) + static_cast<double>(query.rows) * k;
    const double slack = 1.0 / ((1.0 - c.options.src_gap_probability) * (1.0 - c.options.knn_stall_probability));
    const uint64_t timeout = c.options.timeout_cycles > 0 ? c.options.timeout_cycles
                                                          : static_cast<uint64_t>(16.0 * ideal * slack) + 100000;
    RawRun raw = impl_->Raw(static_cast<uint32_t>(n), static_cast<uint32_t>(query.rows), static_cast<uint32_t>(k),
                            metric_reg, static_cast<uint32_t>(dims), static_cast<uint32_t>(first), 0, src, timeout);
    if (raw.status != 0) throw DeviceError("match twin: STATUS " + Hex(raw.status) + " after a run of " +
                                           std::to_string(n) + " train x " + std::to_string(query.rows) + " queries");
    if (raw.out.size() != static_cast<size_t>(query.rows) * k) {
      throw DeviceError("match twin: " + std::to_string(raw.out.size()) + " result beats, expected " +
                        std::to_string(static_cast<size_t>(query.rows) * k));
    }
    NeighbourLists part(k, query.rows);
    for (size_t i = 0; i < raw.out.size(); ++i) part.entries[i] = records::UnpackNeighbour(raw.out[i]);
    if (tile == 0) out.result = part;
    else records::MergeTile(part, &out.result);
    out.stats.core_cycles += raw.core_cycles;
    ++out.stats.runs;
  }
  out.stats.cycles = impl_->cycles - start_cycles;
  return out;
}

MatchTwinRun RunMatchTwin(Metric metric, const ByteRows& query, const ByteRows& train, int k,
                          const MatchTwinOptions& options) {
  MatchTwin twin(options);
  return twin.Run(metric, query, train, k);
}

}  // namespace covis::sim
