#pragma once
// The check every covis driver makes before it touches an IP (FAST, matcher, both ORB IPs): the ID register names
// the IP (another value: wrong bitstream or wrong device-tree node) and VERSION's major is the register map this
// driver speaks (a newer minor is compatible). DeviceError with the device's name and address otherwise.

#include <cstdint>
#include <string>

#include "drivers/device/device.h"

namespace covis::drivers {

struct IpIdentity {
  uint32_t id_offset = 0;
  uint32_t id_value = 0;
  std::string kind;  // how the message names the IP: "FAST", "MATC", "orb_level", ...
  uint32_t version_offset = 0;
  uint32_t version_major = 0;
};

// Reads and checks ID and VERSION; returns VERSION.
uint32_t CheckIpIdentity(Device& device, const IpIdentity& ip);

// "<device name> at 0x<base address>": how driver messages name a device.
std::string DeviceWhere(const Device& device);

}  // namespace covis::drivers
