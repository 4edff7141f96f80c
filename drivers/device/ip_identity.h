#pragma once
// The check every covis driver makes before it touches an IP: is this device the IP the driver speaks, with the
// register map it knows? Two kinds of IP sit in the slots, and the check accepts both:
//  * the hand RTL (hw/ip/*) has ID and VERSION registers and reports its build parameters (MAX_WIDTH, LANES...)
//    in registers of its own;
//  * a Vitis HLS export of the same top function has the same register map without those words (an unmapped
//    address reads 0), so only the device tree can say what it is: the overlay gives every slot a compatible
//    string naming the IP and its register-map major ("covis,fast-accel-1", hw/top/deploy/covis_pl.json) and the
//    build parameters as one-cell properties ("covis,max-width").
// Rules (IdentifyIp): a node whose compatible names another IP is refused; an ID register that reads the IP's ID
// must have a VERSION of the driver's major; an ID that reads 0 is accepted when the node's compatible names the
// IP; any other ID is refused. A platform that cannot tell the node (DeviceInfo::compatible empty), and a
// driver that names no compatible, leave the registers as the only check. DeviceError with the device's name and
// address otherwise.

#include <cstdint>
#include <string>
#include <utility>

#include "drivers/device/device.h"

namespace covis::drivers {

// The compatible string every generic-uio node ends with (uio_pdrv_genirq binds to it); it names no IP.
inline constexpr char kGenericUioCompatible[] = "generic-uio";

struct IpIdentity {
  IpIdentity() = default;
  IpIdentity(uint32_t id_offset_, uint32_t id_value_, std::string kind_, uint32_t version_offset_,
             uint32_t version_major_, std::string compatible_ = {})
      : id_offset(id_offset_),
        id_value(id_value_),
        kind(std::move(kind_)),
        version_offset(version_offset_),
        version_major(version_major_),
        compatible(std::move(compatible_)) {}

  uint32_t id_offset = 0;
  uint32_t id_value = 0;  // 0: the IP has no ID register (a DMA engine); only the device tree names it
  std::string kind;       // how the message names the IP: "FAST", "MATC", "orb_level", ...
  uint32_t version_offset = 0;
  uint32_t version_major = 0;
  // The device-tree compatible of this IP and register-map major, "covis,fast-accel-1"; empty: the driver checks
  // the registers only, whatever the node says.
  std::string compatible;
};

struct IdentifiedIp {
  uint32_t version = 0;          // the VERSION register; 0 for an IP identified by its device-tree node alone
  bool by_registers = false;     // ID and VERSION matched
  bool by_device_tree = false;   // the node's compatible names the IP
  std::string Describe() const;  // "ID + VERSION 0x00010000, compatible": what covis info prints
};

IdentifiedIp IdentifyIp(Device& device, const IpIdentity& ip);

// Reads and checks ID and VERSION as IdentifyIp does; returns VERSION (0 for a Vitis export).
uint32_t CheckIpIdentity(Device& device, const IpIdentity& ip);

// A build parameter of the IP: the register at `offset` when the IP has it (it reads non-zero: the hand RTL
// reports what it was built with), else the node's one-cell property `property` (a Vitis export). DeviceError
// naming both when neither has it.
uint32_t IpParameter(Device& device, uint32_t offset, const std::string& property, const std::string& what);

// Whether the node's compatible names the IP `compatible` / names an IP at all (anything but generic-uio).
bool NodeIsCompatible(const DeviceInfo& info, const std::string& compatible);
bool NodeNamesAnIp(const DeviceInfo& info);

// "<device name> at 0x<base address>": how driver messages name a device.
std::string DeviceWhere(const Device& device);

}  // namespace covis::drivers
