#include "tests/cosim/orb_level/orb_level_harness.h"

#include <stdexcept>
#include <string>

#include <verilated.h>

#include "Vorb_level_accel.h"
#include "regs/orb_level_regs.h"
#include "sim/common/hls_control_master.h"

namespace covis::test {

namespace regs = covis::regs::orb_level;

struct OrbLevelHarness::Model {
  VerilatedContext context;
  std::unique_ptr<Vorb_level_accel> top;
};

OrbLevelHarness::OrbLevelHarness(const sim::DdrOptions& ddr)
    : model_(std::make_unique<Model>()), ddr_(std::make_unique<sim::DdrModel>(ddr)) {
  model_->top = std::make_unique<Vorb_level_accel>(&model_->context, "orb_level");
  auto& t = *model_->top;
  t.ap_rst_n = 0;
  t.ap_clk = 0;
  sim::IdleControlPort(t);
  t.eval();
  for (int i = 0; i < 8; ++i) Tick();
  ddr_->Reset();
  t.ap_rst_n = 1;
  for (int i = 0; i < 4; ++i) Tick();
}

OrbLevelHarness::~OrbLevelHarness() { model_->top->final(); }

void OrbLevelHarness::Tick() {
  auto& t = *model_->top;
  sim::AxiMasterOut m;
  m.araddr = t.m_axi_gmem_ARADDR;
  m.arlen = t.m_axi_gmem_ARLEN;
  m.arvalid = t.m_axi_gmem_ARVALID;
  m.rready = t.m_axi_gmem_RREADY;
  m.awaddr = t.m_axi_gmem_AWADDR;
  m.awlen = t.m_axi_gmem_AWLEN;
  m.awvalid = t.m_axi_gmem_AWVALID;
  m.wdata = t.m_axi_gmem_WDATA;
  m.wstrb = t.m_axi_gmem_WSTRB;
  m.wlast = t.m_axi_gmem_WLAST;
  m.wvalid = t.m_axi_gmem_WVALID;
  m.bready = t.m_axi_gmem_BREADY;
  // The protocol rules the IP promises (bursts of 1..16 beats, never across 4 KiB): checked on every request.
  if (m.arvalid && (m.arlen > 15 || (m.araddr & 0xFFF) + 8u * (m.arlen + 1u) > 0x1000 || (m.araddr & 7))) {
    throw std::runtime_error("orb_level read burst breaks the rules at " + std::to_string(m.araddr));
  }
  if (m.awvalid && (m.awlen > 15 || (m.awaddr & 0xFFF) + 8u * (m.awlen + 1u) > 0x1000 || (m.awaddr & 7))) {
    throw std::runtime_error("orb_level write burst breaks the rules at " + std::to_string(m.awaddr));
  }
  ddr_->Step(m);
  t.ap_clk = 1;
  t.eval();
  const sim::AxiSlaveOut& o = ddr_->out();
  t.m_axi_gmem_ARREADY = o.arready;
  t.m_axi_gmem_RDATA = o.rdata;
  t.m_axi_gmem_RRESP = o.rresp;
  t.m_axi_gmem_RLAST = o.rlast;
  t.m_axi_gmem_RVALID = o.rvalid;
  t.m_axi_gmem_AWREADY = o.awready;
  t.m_axi_gmem_WREADY = o.wready;
  t.m_axi_gmem_BRESP = o.bresp;
  t.m_axi_gmem_BVALID = o.bvalid;
  t.ap_clk = 0;
  t.eval();
  ++cycles_;
}

void OrbLevelHarness::WriteReg(uint32_t offset, uint32_t value) {
  const uint32_t resp = sim::ControlWrite(*model_->top, [this] { Tick(); }, offset, value, "orb_level_accel", 100);
  if (resp != 0) throw std::runtime_error("register write answered " + std::to_string(resp));
}

uint32_t OrbLevelHarness::ReadReg(uint32_t offset) {
  uint32_t data = 0;
  sim::ControlRead(*model_->top, [this] { Tick(); }, offset, &data, "orb_level_accel", 100);
  return data;
}

namespace {
void Upload(sim::DdrModel& ddr, uint32_t base, uint32_t stride, const cv::Mat& image) {
  for (int y = 0; y < image.rows; ++y) ddr.Write(base + uint64_t(y) * stride, image.ptr<uint8_t>(y), image.cols);
}
cv::Mat Download(const sim::DdrModel& ddr, uint32_t base, uint32_t stride, cv::Size size) {
  cv::Mat out(size, CV_8UC1);
  for (int y = 0; y < size.height; ++y) ddr.Read(base + uint64_t(y) * stride, out.ptr<uint8_t>(y), size.width);
  return out;
}
}  // namespace

OrbLevelResult OrbLevelHarness::RunLevel(const OrbLevelRun& run, uint64_t max_cycles) {
  const cv::Mat& level = run.level;
  const uint32_t src_stride = HarnessStride(level.cols);
  const uint32_t blur_stride = HarnessStride(level.cols);
  const uint32_t next_stride = HarnessStride(run.next_size.width);
  Upload(*ddr_, kSrc, src_stride, level);
  if (!run.coefs.empty()) {
    ddr_->Write(kCoefs, reinterpret_cast<const uint8_t*>(run.coefs.data()), run.coefs.size() * 4);
  }
  WriteReg(regs::kSrcAddr, kSrc + run.src_addr_offset);
  WriteReg(regs::kSrcStride, src_stride);
  WriteReg(regs::kWidth, run.width_override >= 0 ? uint32_t(run.width_override) : uint32_t(level.cols));
  WriteReg(regs::kHeight, level.rows);
  WriteReg(regs::kThreshold, run.threshold);
  WriteReg(regs::kEdge, run.edge);
  WriteReg(regs::kCornerAddr, kCorners);
  WriteReg(regs::kCornerCapacity, run.corner_capacity);
  WriteReg(regs::kBlurAddr, kBlur);
  WriteReg(regs::kBlurStride, blur_stride);
  WriteReg(regs::kNextAddr, kNext);
  WriteReg(regs::kNextStride, next_stride);
  WriteReg(regs::kNextWidth, run.next_size.width);
  WriteReg(regs::kNextHeight, run.next_size.height);
  WriteReg(regs::kCoefAddr, kCoefs);
  WriteReg(regs::kGie, 1);
  WriteReg(regs::kIer, regs::kIrqDone);

  OrbLevelResult result;
  const uint64_t read0 = ddr_->bytes_read(), written0 = ddr_->bytes_written();
  const uint64_t start = cycles_;
  WriteReg(regs::kCtrl, regs::kCtrlStart);
  for (uint64_t i = 0; i < max_cycles && !model_->top->__SYM__interrupt; ++i) Tick();
  result.irq = model_->top->__SYM__interrupt;
  result.harness_cycles = cycles_ - start;
  result.bytes_read = ddr_->bytes_read() - read0;
  result.bytes_written = ddr_->bytes_written() - written0;
  if (!result.irq) return result;
  WriteReg(regs::kIsr, regs::kIrqDone);  // toggle-on-write clears it
  const uint32_t ctrl = ReadReg(regs::kCtrl);
  if (!(ctrl & regs::kCtrlIdle)) throw std::runtime_error("orb_level not idle after its interrupt");
  result.status = ReadReg(regs::kStatus);
  result.corner_count = ReadReg(regs::kCornerCount);
  result.cycles = ReadReg(regs::kCycles);
  const uint32_t written = std::min(result.corner_count, run.corner_capacity);
  std::vector<uint32_t> records(written);
  if (written) ddr_->Read(kCorners, reinterpret_cast<uint8_t*>(records.data()), written * 4ull);
  for (uint32_t r : records) {
    result.corners.push_back(FastCorner{int32_t(r & 0xFFF), int32_t((r >> 12) & 0xFFF), uint8_t(r >> 24)});
  }
  result.blur = Download(*ddr_, kBlur, blur_stride, level.size());
  if (run.next_size.width > 0) result.next = Download(*ddr_, kNext, next_stride, run.next_size);
  return result;
}

}  // namespace covis::test
