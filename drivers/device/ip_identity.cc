#include "drivers/device/ip_identity.h"

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"

namespace covis::drivers {

std::string DeviceWhere(const Device& device) { return device.info().name + " at " + Hex(device.info().base_address); }

uint32_t CheckIpIdentity(Device& device, const IpIdentity& ip) {
  const uint32_t id = device.Read32(ip.id_offset);
  const uint32_t version = device.Read32(ip.version_offset);
  if (id != ip.id_value) {
    throw DeviceError(DeviceWhere(device) + ": ID register reads " + Hex(id) + ", expected " + Hex(ip.id_value) +
                      " (" + ip.kind + "): wrong bitstream or wrong device-tree node");
  }
  if ((version >> 16) != ip.version_major) {
    throw DeviceError(DeviceWhere(device) + ": register map version " + Hex(version) + " has major " +
                      std::to_string(version >> 16) + ", this driver speaks major " + std::to_string(ip.version_major));
  }
  return version;
}

}  // namespace covis::drivers
