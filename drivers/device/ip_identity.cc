#include "drivers/device/ip_identity.h"

#include <algorithm>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"

namespace covis::drivers {

namespace {

std::string CompatibleList(const DeviceInfo& info) {
  std::string list;
  for (const auto& c : info.compatible) list += (list.empty() ? "\"" : ", \"") + c + "\"";
  return list.empty() ? "none" : list;
}

}  // namespace

std::string DeviceWhere(const Device& device) { return device.info().name + " at " + Hex(device.info().base_address); }

bool NodeIsCompatible(const DeviceInfo& info, const std::string& compatible) {
  return !compatible.empty() &&
         std::find(info.compatible.begin(), info.compatible.end(), compatible) != info.compatible.end();
}

bool NodeNamesAnIp(const DeviceInfo& info) {
  return std::any_of(info.compatible.begin(), info.compatible.end(),
                     [](const std::string& c) { return c != kGenericUioCompatible; });
}

std::string IdentifiedIp::Describe() const {
  if (by_registers && by_device_tree) return "ID + VERSION " + Hex(version) + ", device-tree compatible";
  if (by_registers) return "ID + VERSION " + Hex(version);
  if (by_device_tree) return "device-tree compatible (no ID register)";
  return "unchecked";
}

IdentifiedIp IdentifyIp(Device& device, const IpIdentity& ip) {
  const DeviceInfo& info = device.info();
  IdentifiedIp result;
  result.by_device_tree = NodeIsCompatible(info, ip.compatible);
  if (!ip.compatible.empty() && !result.by_device_tree && NodeNamesAnIp(info)) {
    throw DeviceError(DeviceWhere(device) + ": the device-tree node is compatible with " + CompatibleList(info) +
                      ", not \"" + ip.compatible + "\" (" + ip.kind +
                      "): another IP in this slot, or an overlay for another register map");
  }
  if (ip.id_value == 0) return result;
  const uint32_t id = device.Read32(ip.id_offset);
  if (id == ip.id_value) {
    result.version = device.Read32(ip.version_offset);
    if ((result.version >> 16) != ip.version_major) {
      throw DeviceError(DeviceWhere(device) + ": register map version " + Hex(result.version) + " has major " +
                        std::to_string(result.version >> 16) + ", this driver speaks major " +
                        std::to_string(ip.version_major));
    }
    result.by_registers = true;
    return result;
  }
  // A Vitis export has no ID register: the word reads 0, and only the node can say what the IP is.
  if (id == 0 && result.by_device_tree) return result;
  if (id == 0) {
    throw DeviceError(DeviceWhere(device) + ": ID register reads " + Hex(id) + ", expected " + Hex(ip.id_value) + " (" +
                      ip.kind + "), and the device-tree node does not name the IP (compatible: " +
                      CompatibleList(info) + "): an IP without ID registers (a Vitis export) needs the overlay's \"" +
                      ip.compatible + "\"");
  }
  throw DeviceError(DeviceWhere(device) + ": ID register reads " + Hex(id) + ", expected " + Hex(ip.id_value) + " (" +
                    ip.kind + "): wrong bitstream or wrong device-tree node");
}

uint32_t CheckIpIdentity(Device& device, const IpIdentity& ip) { return IdentifyIp(device, ip).version; }

uint32_t IpParameter(Device& device, uint32_t offset, const std::string& property, const std::string& what) {
  if (const uint32_t value = device.Read32(offset); value != 0) return value;
  const auto& properties = device.info().properties;
  if (const auto it = properties.find(property); it != properties.end() && it->second != 0) return it->second;
  throw DeviceError(DeviceWhere(device) + ": the " + what + " register reads 0 and the device-tree node has no \"" +
                    property + "\" property (an IP without parameter registers, a Vitis export, reports its build "
                    "parameters through the overlay)");
}

}  // namespace covis::drivers
