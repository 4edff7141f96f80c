#pragma once
// One ORB IP (orb_level_accel or orb_patch_accel) seen through the device interface: the identity check
// (ip_identity.h: ID and VERSION registers of the hand RTL, or the device-tree compatible of a Vitis export), the
// ap_ctrl_hs start / done handshake with its interrupt, and a STATUS word decoded into words. Both IPs follow the
// same accelerator convention (control block at 0x00..0x0C, ID / VERSION read-only), so the handshake is written
// once here; the passes that use them are in orb_driver.cc.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "drivers/device/device.h"
#include "drivers/device/ip_identity.h"

namespace covis::drivers {

// What the driver needs to know of one IP's register map (all from the generated regs/<ip>_regs.h).
struct OrbIpMap {
  const char* kind;  // "orb_level", "orb_patch": for messages
  uint32_t id_offset, id_value, version_offset, version_major;
  std::string compatible;  // "covis,orb-level-accel-1": the overlay's node of this IP and register-map major
  uint32_t status_offset, cycles_offset;
  // STATUS bit -> meaning, for messages.
  std::vector<std::pair<uint32_t, const char*>> status_bits;
};

class OrbIp {
 public:
  // Opens `device_name` and identifies the IP (IdentifyIp): DeviceError on a mismatch (another bitstream, a register
  // map this driver does not speak, or a node naming another IP). Enables the done interrupt at the IP and leaves it
  // acknowledged, its stale events dropped and the line enabled, whatever an earlier process left behind.
  OrbIp(Platform& platform, const std::string& device_name, const OrbIpMap& map);

  void Write(uint32_t offset, uint32_t value) { device_->Write32(offset, value); }
  uint32_t Read(uint32_t offset) { return device_->Read32(offset); }

  // Sets ap_start. DeviceError when the IP is not idle (a previous run never finished).
  void Start();
  // Waits for done (interrupt), acknowledges it (ISR toggle-on-write, CTRL done clear-on-read) and re-enables the
  // line. DeviceError naming `what` and the timeout when done does not come. Returns the IP's CYCLES register.
  uint32_t Wait(std::chrono::microseconds timeout, const std::string& what);
  // STATUS of the last run, with `allowed` bits masked off; DeviceError naming every other set bit and `what`.
  void CheckStatus(uint32_t allowed, const std::string& what);
  // Acknowledges a pending interrupt, drops the events UIO counted for it and re-enables the line (after a reset).
  void Acknowledge();
  // A build parameter (IpParameter): the register at `offset`, else the node's one-cell `property`.
  uint32_t Parameter(uint32_t offset, const std::string& property, const std::string& what);

  uint32_t version() const { return identity_.version; }  // 0 for a Vitis export (no VERSION register)
  const IdentifiedIp& identity() const { return identity_; }
  const DeviceInfo& info() const { return device_->info(); }
  // "orb_level_accel at 0x40000000".
  std::string where() const;

 private:
  std::unique_ptr<Device> device_;
  OrbIpMap map_;
  IdentifiedIp identity_;
  bool running_ = false;
};

}  // namespace covis::drivers
