#include "drivers/device/axi_dma.h"

#include <string>
#include <utility>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"

namespace covis::drivers {

void AxiDmaOptions::Check() const {
  if (length_bits < 8 || length_bits > 26) {
    throw InputError("DMA length register width " + std::to_string(length_bits) + " must be 8..26 bits (PG021)");
  }
  if (reset_timeout.count() <= 0) throw InputError("DMA reset timeout must be positive");
}

AxiDma::AxiDma(Device& device, const AxiDmaOptions& options, const DmaRegion& region)
    : device_(device), options_(options), region_(region) {
  options_.Check();
}

std::string AxiDma::DescribeStatus(uint32_t sr) {
  std::string text = Hex(sr);
  const std::pair<uint32_t, const char*> bits[] = {{dma::kSrHalted, "halted"},     {dma::kSrIdle, "idle"},
                                                    {dma::kSrIntErr, "DMAIntErr"}, {dma::kSrSlvErr, "DMASlvErr"},
                                                    {dma::kSrDecErr, "DMADecErr"}, {dma::kSrIocIrq, "IOC"},
                                                    {dma::kSrErrIrq, "Err_Irq"}};
  std::string names;
  for (const auto& [bit, name] : bits) {
    if (!(sr & bit)) continue;
    if (!names.empty()) names += ' ';
    names += name;
  }
  return text + (names.empty() ? " (busy)" : " (" + names + ")");
}

void AxiDma::Reset() {
  device_.Write32(dma::kMm2sCr, dma::kCrReset);
  // The reset bit self-clears when the engine is back; poll with a wall-clock bound (board) — on the twin each
  // read advances the fabric clock, so the loop also ends there.
  const auto deadline = std::chrono::steady_clock::now() + options_.reset_timeout;
  int polls = 0;
  while (device_.Read32(dma::kMm2sCr) & dma::kCrReset) {
    if (++polls > 1000 && std::chrono::steady_clock::now() > deadline) {
      throw DeviceError("DMA " + device_.info().name + " at " + Hex(device_.info().base_address) +
                        ": soft reset did not complete");
    }
  }
  device_.Write32(dma::kMm2sCr, dma::kCrRunStop | dma::kCrErrIrqEn);
  device_.Write32(dma::kS2mmCr, dma::kCrRunStop | dma::kCrIocIrqEn | dma::kCrErrIrqEn);
  device_.Write32(dma::kS2mmSr, dma::kSrIocIrq | dma::kSrErrIrq);
  // A transfer that outlived a timeout may have counted an interrupt since the last wait.
  device_.DiscardInterrupts();
  device_.EnableInterrupt();
  mm2s_busy_ = false;
}

void AxiDma::CheckTransfer(const DmaBuffer& buffer, size_t bytes, const char* what) const {
  const std::string where = std::string(what) + " buffer " + Hex(buffer.bus_address()) + "+" + std::to_string(bytes);
  if (bytes == 0) throw DeviceError(where + ": a DMA transfer cannot be empty");
  if (bytes > buffer.size()) {
    throw DeviceError(where + ": larger than the buffer (" + std::to_string(buffer.size()) + " bytes)");
  }
  if (bytes > max_transfer_bytes()) {
    throw DeviceError(where + ": " + std::to_string(bytes) + " bytes exceed the DMA's " +
                      std::to_string(options_.length_bits) + "-bit length register (at most " +
                      std::to_string(max_transfer_bytes()) + " bytes); build the DMA with a wider length register");
  }
  if (buffer.bus_address() % dma::kAddressAlignment != 0) {
    throw DeviceError(where + ": bus address not aligned to " + std::to_string(dma::kAddressAlignment) +
                      " bytes (the DMA has no realignment engine)");
  }
  if (!region_.Contains(buffer.bus_address(), bytes)) {
    throw DeviceError(where + ": outside the DMA region " + Hex(region_.bus_base) + "+" + Hex(region_.size));
  }
}

void AxiDma::StartS2mm(const DmaBuffer& buffer, size_t capacity) {
  CheckTransfer(buffer, capacity, "S2MM");
  s2mm_address_ = buffer.bus_address();
  device_.Write32(dma::kS2mmDa, static_cast<uint32_t>(buffer.bus_address()));
  device_.Write32(dma::kS2mmLength, static_cast<uint32_t>(capacity));
}

void AxiDma::StartMm2s(const DmaBuffer& buffer, size_t bytes) {
  CheckTransfer(buffer, bytes, "MM2S");
  if (mm2s_busy_) {
    const uint32_t sr = device_.Read32(dma::kMm2sSr);
    if (!(sr & dma::kSrIdle)) {
      throw DeviceError("DMA " + device_.info().name + " at " + Hex(device_.info().base_address) +
                        ": MM2S is still busy with the transfer from " + Hex(mm2s_address_) + " (status " +
                        DescribeStatus(sr) + "); LENGTH of the transfer from " + Hex(buffer.bus_address()) +
                        " is not written before Idle");
    }
  }
  mm2s_address_ = buffer.bus_address();
  mm2s_busy_ = true;
  device_.Write32(dma::kMm2sSa, static_cast<uint32_t>(buffer.bus_address()));
  device_.Write32(dma::kMm2sLength, static_cast<uint32_t>(bytes));
}

size_t AxiDma::WaitS2mm(std::chrono::microseconds timeout) {
  const std::string name = "DMA " + device_.info().name + " at " + Hex(device_.info().base_address);
  if (!device_.WaitInterrupt(timeout)) {
    throw DeviceError(name + ": S2MM transfer to " + Hex(s2mm_address_) + " did not complete within " +
                      std::to_string(timeout.count()) + " us (S2MM status " +
                      DescribeStatus(device_.Read32(dma::kS2mmSr)) + "; MM2S from " + Hex(mm2s_address_) +
                      " status " + DescribeStatus(device_.Read32(dma::kMm2sSr)) + ")");
  }
  const uint32_t sr = device_.Read32(dma::kS2mmSr);
  // Acknowledge at the IP before unmasking the line, or a level interrupt fires again at once.
  device_.Write32(dma::kS2mmSr, dma::kSrIocIrq | dma::kSrErrIrq);
  device_.EnableInterrupt();
  if (sr & dma::kSrErrors) {
    throw DeviceError(name + ": S2MM transfer to " + Hex(s2mm_address_) + " failed: status " + DescribeStatus(sr));
  }
  // An MM2S error (the twin's line carries MM2S errors too) is the reason S2MM stopped. MM2S may also still hold
  // data the IP refused (a bad-parameter run ends at once without reading its stream): that is the driver's to
  // judge after the IP's status, with CheckMm2sDone.
  NoteMm2s(device_.Read32(dma::kMm2sSr));
  if (!(sr & dma::kSrIocIrq)) {
    throw DeviceError(name + ": interrupt without S2MM completion (status " + DescribeStatus(sr) + ")");
  }
  return device_.Read32(dma::kS2mmLength);
}

void AxiDma::NoteMm2s(uint32_t sr) {
  if (sr & dma::kSrErrors) {
    throw DeviceError("DMA " + device_.info().name + " at " + Hex(device_.info().base_address) +
                      ": MM2S transfer from " + Hex(mm2s_address_) + " failed: status " + DescribeStatus(sr));
  }
  if (sr & dma::kSrIdle) mm2s_busy_ = false;
}

void AxiDma::CheckMm2sDone() {
  if (!mm2s_busy_) return;  // WaitS2mm saw it Idle
  const uint32_t sr = device_.Read32(dma::kMm2sSr);
  NoteMm2s(sr);
  if (mm2s_busy_) {
    throw DeviceError("DMA " + device_.info().name + " at " + Hex(device_.info().base_address) +
                      ": MM2S transfer from " + Hex(mm2s_address_) + " has not completed (status " +
                      DescribeStatus(sr) + ") although S2MM has");
  }
}

}  // namespace covis::drivers
