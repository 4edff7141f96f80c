#include "drivers/orb/orb_ip.h"

#include <cstdio>

#include "drivers/device/errors.h"

namespace covis::drivers {

namespace {
// The ap_ctrl_hs block every covis accelerator has (docs/architecture.md, accelerator conventions).
constexpr uint32_t kCtrl = 0x00, kGie = 0x04, kIer = 0x08, kIsr = 0x0C;
constexpr uint32_t kCtrlStart = 1u << 0, kCtrlIdle = 1u << 2, kIrqDone = 1u << 0;
}  // namespace

std::string OrbHex(uint64_t value) {
  char text[32];
  std::snprintf(text, sizeof(text), "0x%08llx", static_cast<unsigned long long>(value));
  return text;
}

OrbIp::OrbIp(Platform& platform, const std::string& device_name, const OrbIpMap& map)
    : device_(platform.Open(device_name)), map_(map) {
  const uint32_t id = device_->Read32(map_.id_offset);
  version_ = device_->Read32(map_.version_offset);
  if (id != map_.id_value) {
    throw DeviceError(where() + ": ID register reads " + OrbHex(id) + ", expected " + OrbHex(map_.id_value) + " (" +
                      map_.kind + "): wrong bitstream or wrong device-tree node");
  }
  if ((version_ >> 16) != map_.version_major) {
    throw DeviceError(where() + ": register map version " + OrbHex(version_) + " has major " +
                      std::to_string(version_ >> 16) + ", this driver speaks major " +
                      std::to_string(map_.version_major));
  }
  Acknowledge();
  device_->Write32(kGie, 1);
  device_->Write32(kIer, kIrqDone);
}

std::string OrbIp::where() const { return device_->info().name + " at " + OrbHex(device_->info().base_address); }

void OrbIp::Acknowledge() {
  const uint32_t isr = device_->Read32(kIsr);
  if (isr != 0) device_->Write32(kIsr, isr);  // toggle-on-write: clears exactly what was set
  device_->EnableInterrupt();
  running_ = false;
}

void OrbIp::Start() {
  const uint32_t ctrl = device_->Read32(kCtrl);
  if ((ctrl & kCtrlIdle) == 0) {
    throw DeviceError(where() + ": not idle before start (CTRL " + OrbHex(ctrl) + "): a previous run never finished");
  }
  device_->Write32(kCtrl, kCtrlStart);
  running_ = true;
}

uint32_t OrbIp::Wait(std::chrono::microseconds timeout, const std::string& what) {
  if (!running_) throw std::logic_error("OrbIp::Wait without Start");
  if (!device_->WaitInterrupt(timeout)) {
    throw DeviceError(where() + ": " + what + " did not complete within " +
                      std::to_string(static_cast<double>(timeout.count()) / 1e3) + " ms (CTRL " +
                      OrbHex(device_->Read32(kCtrl)) + ")");
  }
  running_ = false;
  const uint32_t isr = device_->Read32(kIsr);
  device_->Write32(kIsr, isr);
  (void)device_->Read32(kCtrl);  // ap_done is clear-on-read
  device_->EnableInterrupt();
  if ((isr & kIrqDone) == 0) {
    throw DeviceError(where() + ": " + what + ": interrupt without the done bit (ISR " + OrbHex(isr) + ")");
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
  if (status & ~known) bits += std::string(bits.empty() ? "" : ", ") + "unknown bits " + OrbHex(status & ~known);
  throw DeviceError(where() + ": " + what + ": status register " + OrbHex(status) + " (" + bits + ")");
}

}  // namespace covis::drivers
