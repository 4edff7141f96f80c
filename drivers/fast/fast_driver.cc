#include "drivers/fast/fast_driver.h"

#include <chrono>
#include <cstdio>
#include <cstring>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"
#include "drivers/device/ip_identity.h"
#include "regs/fast_regs.h"

namespace covis::drivers {

namespace regs = covis::regs::fast;

std::string FastAccelCompatible() { return "covis,fast-accel-" + std::to_string(regs::kVersionMajor); }

namespace {

IpIdentity FastAccelIdentity() {
  return IpIdentity{regs::kId, regs::kIdValue, "FAST", regs::kVersion, regs::kVersionMajor, FastAccelCompatible()};
}

IpIdentity FramerIdentity() {
  return IpIdentity{framer::kId, framer::kIdValue, "video framer", framer::kVersion, framer::kVersionMajor,
                    kVideoFramerCompatible};
}

// PG021 has no ID register: only the node can say what the slot holds.
IpIdentity DmaIdentity() { return IpIdentity{0, 0, "AXI DMA", 0, 0, kAxiDmaCompatible}; }

}  // namespace

void FastDriverOptions::Check() const {
  if (accel_device.empty() || dma_device.empty() || framer_device.empty()) {
    throw InputError("FAST driver: device names must not be empty");
  }
  if (timeout.count() <= 0) throw InputError("FAST driver: timeout must be positive");
  dma.Check();
}

FastDriver::FastDriver(Platform& platform, const FastDriverOptions& options) : platform_(platform), options_(options) {
  options_.Check();
  accel_ = platform_.Open(options_.accel_device);
  dma_device_ = platform_.Open(options_.dma_device);
  framer_ = platform_.Open(options_.framer_device);

  identity_ = IdentifyIp(*accel_, FastAccelIdentity());
  version_ = identity_.version;
  max_width_ = IpParameter(*accel_, regs::kMaxWidth, "covis,max-width", "MAX_WIDTH");
  IdentifyIp(*framer_, FramerIdentity());
  IdentifyIp(*dma_device_, DmaIdentity());
  dma_ = std::make_unique<AxiDma>(*dma_device_, options_.dma, platform_.dma_region());
  dma_->Reset();
  // The driver waits for the DMA's S2MM interrupt, then for the IP's done interrupt.
  accel_->Write32(regs::kGie, 1);
  accel_->Write32(regs::kIer, regs::kIrqDone);
  RearmInterrupt();
}

void FastDriver::SoftReset() {
  dma_->Reset();
  RearmInterrupt();
}

// A done that an earlier process (or a run that timed out) left set would hold the level line high, and UIO
// masks the line after counting its event until it is enabled again: acknowledge at the IP first, then drop the
// counted event, then unmask.
void FastDriver::RearmInterrupt() {
  accel_->Write32(regs::kIsr, accel_->Read32(regs::kIsr));  // toggle-on-write: clears what was set
  accel_->DiscardInterrupts();
  accel_->EnableInterrupt();
}

std::vector<FastRecord> FastDriver::Detect(const uint8_t* pixels, size_t stride, uint32_t width, uint32_t height,
                                           uint32_t threshold) {
  if (!pixels || width == 0 || height == 0 || stride < width) {
    throw InputError("FAST driver: needs a frame of at least one pixel (got " + std::to_string(width) + "x" +
                     std::to_string(height) + ", stride " + std::to_string(stride) + ")");
  }
  if (width > max_width_ || height > regs::kMaxHeight) {
    throw DeviceError(DeviceWhere(*accel_) + ": image " + std::to_string(width) + "x" + std::to_string(height) +
                      " exceeds the IP's limits (MAX_WIDTH " + std::to_string(max_width_) + ", max height " +
                      std::to_string(regs::kMaxHeight) + ")");
  }
  const size_t pixel_bytes = static_cast<size_t>(width) * height;
  const size_t record_bytes = ((FastMaxRecords(width, height) * 4 + 7) / 8) * 8;

  auto pixels_buffer = platform_.Allocate(pixel_bytes, 64);
  auto records_buffer = platform_.Allocate(record_bytes, 64);
  // Every limit is checked before the first register write.
  dma_->CheckTransfer(*pixels_buffer, pixel_bytes, "FAST pixel");
  dma_->CheckTransfer(*records_buffer, record_bytes, "FAST record");

  for (uint32_t y = 0; y < height; ++y) std::memcpy(pixels_buffer->data() + y * width, pixels + y * stride, width);
  pixels_buffer->SyncForDevice();

  const auto counters_before = platform_.Counters();
  const auto wall_before = std::chrono::steady_clock::now();

  framer_->Write32(framer::kLineBeats, width);
  accel_->Write32(regs::kWidth, width);
  accel_->Write32(regs::kHeight, height);
  accel_->Write32(regs::kThreshold, threshold);
  dma_->StartS2mm(*records_buffer, record_bytes);
  accel_->Write32(regs::kCtrl, regs::kCtrlStart);
  dma_->StartMm2s(*pixels_buffer, pixel_bytes);
  const size_t received = dma_->WaitS2mm(options_.timeout);

  // The records are in memory; the IP signals done right after its last beat.
  if (!accel_->WaitInterrupt(options_.timeout)) {
    throw DeviceError(DeviceWhere(*accel_) + ": records arrived but the IP did not signal done (CTRL " +
                      Hex(accel_->Read32(regs::kCtrl)) + ")");
  }
  const uint32_t isr = accel_->Read32(regs::kIsr);
  accel_->Write32(regs::kIsr, isr);  // toggle-on-write: clears what was set
  accel_->EnableInterrupt();
  if (!(isr & regs::kIrqDone)) {
    throw DeviceError(DeviceWhere(*accel_) + ": interrupt without the done bit (ISR " + Hex(isr) + ", CTRL " +
                      Hex(accel_->Read32(regs::kCtrl)) + ")");
  }
  const uint32_t status = accel_->Read32(regs::kStatus);
  const uint32_t count = accel_->Read32(regs::kCornerCount);
  if (status != 0) {
    throw DeviceError(DeviceWhere(*accel_) + ": status register " + Hex(status) +
                      ((status & regs::kStatusFraming) ? " (framing: TUSER/TLAST misplaced)" : "") +
                      ((status & regs::kStatusBadWidth) ? " (bad width)" : "") +
                      ((status & regs::kStatusBadHeight) ? " (bad height)" : "") +
                      ((status & regs::kStatusBadThreshold) ? " (bad threshold)" : ""));
  }

  dma_->CheckMm2sDone();  // a clean run read every pixel
  records_buffer->SyncForCpu();
  if (received != (static_cast<size_t>(count) + 1) * 4) {
    throw DeviceError(DeviceWhere(*accel_) + ": DMA wrote " + std::to_string(received) + " bytes to " +
                      Hex(records_buffer->bus_address()) + " but the IP reports " + std::to_string(count) +
                      " corners (+1 terminator record of 4 bytes)");
  }
  std::vector<FastRecord> corners;
  corners.reserve(count);
  const uint8_t* p = records_buffer->data();
  for (uint32_t i = 0; i <= count; ++i) {
    uint32_t record;
    std::memcpy(&record, p + 4 * i, 4);
    const uint64_t address = records_buffer->bus_address() + 4 * i;
    if (i == count) {
      if (!IsFastTerminator(record)) {
        throw DeviceError(DeviceWhere(*accel_) + ": record " + std::to_string(i) + " at " + Hex(address) + " is " +
                          Hex(record) + ", expected the terminator " + Hex(kFastTerminatorRecord));
      }
      break;
    }
    const FastRecord r = UnpackFastRecord(record);
    if (!IsValidFastCorner(r, corners.empty() ? nullptr : &corners.back(), width, height)) {
      throw DeviceError(DeviceWhere(*accel_) + ": record " + std::to_string(i) + " at " + Hex(address) + " (" +
                        Hex(record) + ": x " + std::to_string(r.x) + ", y " + std::to_string(r.y) + ", score " +
                        std::to_string(r.score) + ") is not a valid corner of a " + std::to_string(width) + "x" +
                        std::to_string(height) + " image in raster order");
    }
    corners.push_back(r);
  }

  last_run_ = FastRunStats{};
  last_run_.corners = corners.size();
  last_run_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_before).count();
  if (const auto after = platform_.Counters(); after && counters_before) {
    last_run_.cycles = after->cycles - counters_before->cycles;
    last_run_.clock_hz = after->clock_hz;
    last_run_.wall_seconds = after->wall_seconds - counters_before->wall_seconds;
  }
  return corners;
}

}  // namespace covis::drivers
