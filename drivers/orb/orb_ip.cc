#include "drivers/orb/orb_ip.h"

#include <stdexcept>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"

namespace covis::drivers {

namespace {
// The ap_ctrl_hs block every covis accelerator has (docs/architecture.md, accelerator conventions).
constexpr uint32_t kCtrl = 0x00, kGie = 0x04, kIer = 0x08, kIsr = 0x0C;
constexpr uint32_t kCtrlStart = 1u << 0, kCtrlIdle = 1u << 2, kIrqDone = 1u << 0;
}  // namespace

OrbIp::OrbIp(Platform& platform, const std::string& device_name, const OrbIpMap& map)
    : device_(platform.Open(device_name)), map_(map) {
  identity_ = IdentifyIp(*device_, IpIdentity{map_.id_offset, map_.id_value, map_.kind, map_.version_offset,
                                              map_.version_major, map_.compatible});
  device_->Write32(kGie, 1);
  device_->Write32(kIer, kIrqDone);
  Acknowledge();
}

uint32_t OrbIp::Parameter(uint32_t offset, const std::string& property, const std::string& what) {
  return IpParameter(*device_, offset, property, what);
}

std::string OrbIp::where() const { return DeviceWhere(*device_); }

void OrbIp::Acknowledge() {
  const uint32_t isr = device_->Read32(kIsr);
  if (isr != 0) device_->Write32(kIsr, isr);  // toggle-on-write: clears exactly what was set
  // A done left set held the level line high and UIO counted it (and masked the line): drop that event before
  // unmasking, or the next wait ends at once.
  device_->DiscardInterrupts();
  device_->EnableInterrupt();
  running_ = false;
}

void OrbIp::Start() {
  const uint32_t ctrl = device_->Read32(kCtrl);
  if ((ctrl & kCtrlIdle) == 0) {
    throw DeviceError(where() + ": not idle before start (CTRL " + Hex(ctrl) + "): a previous run never finished");
  }
  device_->Write32(kCtrl, kCtrlStart);
  running_ = true;
}

uint32_t OrbIp::Wait(std::chrono::microseconds timeout, const std::string& what) {
  if (!running_) throw std::logic_error("OrbIp::Wait without Start");
  if (!device_->WaitInterrupt(timeout)) {
    throw DeviceError(where() + ": " + what + " did not complete within " +
                      std::to_string(static_cast<double>(timeout.count()) / 1e3) + " ms (CTRL " +
                      Hex(device_->Read32(kCtrl)) + ")");
  }
  running_ = false;
  const uint32_t isr = device_->Read32(kIsr);
  device_->Write32(kIsr, isr);
  (void)device_->Read32(kCtrl);  // ap_done is clear-on-read
  device_->EnableInterrupt();
  if ((isr & kIrqDone) == 0) {
    throw DeviceError(where() + ": " + what + ": interrupt without the done bit (ISR " + Hex(isr) + ")");
  }
  return device_->Read32(map_.cycles_offset);
}

void OrbIp::CheckStatus(uint32_t allowed, const std::string& what) {
  const uint32_t status = device_->Read32(map_.status_offset) & ~allowed;
  if (status == 0) return;
  std::string bits;
  uint32_t known = 0;
  for (const auto& [bit, meaning] : map_.status_bits) {
    known |= bit;
    if (status & bit) bits += std::string(bits.empty() ? "" : ", ") + meaning;
  }
  if (status & ~known) bits += std::string(bits.empty() ? "" : ", ") + "unknown bits " + Hex(status & ~known);
  throw DeviceError(where() + ": " + what + ": status register " + Hex(status) + " (" + bits + ")");
}

}  // namespace covis::drivers
