#include "drivers/device/ip_identity.h"

#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "sw/core/error.h"

namespace covis::drivers {
namespace {

// A register window that answers fixed values (0 where nothing is mapped, as a Vitis export does), under a
// device-tree node with the given compatible strings and cells.
class Registers : public Device {
 public:
  explicit Registers(std::map<uint32_t, uint32_t> values, std::vector<std::string> compatible = {},
                     std::map<std::string, uint32_t> properties = {})
      : values_(std::move(values)) {
    info_.name = "x_accel";
    info_.base_address = 0x4000'0000;
    info_.window_size = 0x1'0000;
    info_.location = "test";
    info_.compatible = std::move(compatible);
    info_.properties = std::move(properties);
  }
  const DeviceInfo& info() const override { return info_; }
  uint32_t Read32(uint32_t offset) override { return values_.count(offset) ? values_.at(offset) : 0; }
  void Write32(uint32_t, uint32_t) override {}
  void EnableInterrupt() override {}
  bool WaitInterrupt(std::chrono::microseconds) override { return false; }

 private:
  DeviceInfo info_;
  std::map<uint32_t, uint32_t> values_;
};

const IpIdentity kIp{0x10, 0x4641'5354, "FAST", 0x14, 1, "covis,fast-accel-1"};

std::string Refusal(Registers regs) {
  try {
    CheckIpIdentity(regs, kIp);
  } catch (const DeviceError& e) {
    return e.what();
  }
  return "";
}

TEST(IpIdentity, TheRightIpAndAnyMinorPass) {
  Registers a({{0x10, 0x4641'5354}, {0x14, 0x0001'0000}});
  EXPECT_EQ(CheckIpIdentity(a, kIp), 0x0001'0000u);
  Registers b({{0x10, 0x4641'5354}, {0x14, 0x0001'0007}});
  EXPECT_EQ(CheckIpIdentity(b, kIp), 0x0001'0007u);
}

TEST(IpIdentity, AnotherIdOrMajorIsRefusedNamingTheDevice) {
  EXPECT_EQ(Refusal(Registers({{0x10, 0x4D41'5443}, {0x14, 0x0001'0000}})),
            "x_accel at 0x40000000: ID register reads 0x4d415443, expected 0x46415354 (FAST): wrong bitstream or "
            "wrong device-tree node");
  EXPECT_EQ(Refusal(Registers({{0x10, 0x4641'5354}, {0x14, 0x0002'0000}})),
            "x_accel at 0x40000000: register map version 0x00020000 has major 2, this driver speaks major 1");
}

TEST(IpIdentity, AVitisExportIsIdentifiedByItsNodeAlone) {
  Registers vitis({}, {"covis,fast-accel-1", "generic-uio"});
  const IdentifiedIp ip = IdentifyIp(vitis, kIp);
  EXPECT_TRUE(ip.by_device_tree);
  EXPECT_FALSE(ip.by_registers);
  EXPECT_EQ(ip.version, 0u);
  EXPECT_EQ(ip.Describe(), "device-tree compatible (no ID register)");
  Registers rtl({{0x10, 0x4641'5354}, {0x14, 0x0001'0003}}, {"covis,fast-accel-1", "generic-uio"});
  EXPECT_EQ(IdentifyIp(rtl, kIp).Describe(), "ID + VERSION 0x00010003, device-tree compatible");
  // The twin without compatibles and an overlay that names no IP: the registers alone.
  Registers bare({{0x10, 0x4641'5354}, {0x14, 0x0001'0000}}, {"generic-uio"});
  EXPECT_EQ(IdentifyIp(bare, kIp).Describe(), "ID + VERSION 0x00010000");
}

TEST(IpIdentity, ANodeNamingAnotherIpOrRegisterMapIsRefused) {
  // Even with the right ID: the overlay says this slot holds something else.
  EXPECT_EQ(Refusal(Registers({{0x10, 0x4641'5354}, {0x14, 0x0001'0000}}, {"covis,match-accel-2", "generic-uio"})),
            "x_accel at 0x40000000: the device-tree node is compatible with \"covis,match-accel-2\", \"generic-uio\", "
            "not \"covis,fast-accel-1\" (FAST): another IP in this slot, or an overlay for another register map");
  EXPECT_NE(Refusal(Registers({}, {"covis,fast-accel-2", "generic-uio"})).find("not \"covis,fast-accel-1\""),
            std::string::npos);
  // A non-zero ID that is not the IP's is another IP, whatever the node says.
  EXPECT_NE(Refusal(Registers({{0x10, 0x4D41'5443}}, {"covis,fast-accel-1"})).find("ID register reads 0x4d415443"),
            std::string::npos);
  // ID 0 under a node that does not name the IP: nothing says what it is.
  EXPECT_EQ(Refusal(Registers({}, {"generic-uio"})),
            "x_accel at 0x40000000: ID register reads 0x00000000, expected 0x46415354 (FAST), and the device-tree node "
            "does not name the IP (compatible: \"generic-uio\"): an IP without ID registers (a Vitis export) needs "
            "the overlay's \"covis,fast-accel-1\"");
}

TEST(IpIdentity, ADriverNamingNoCompatibleChecksTheRegistersOnly) {
  const IpIdentity registers_only{0x10, 0x4641'5354, "FAST", 0x14, 1};
  Registers rtl({{0x10, 0x4641'5354}, {0x14, 0x0001'0000}}, {"covis,fast-accel-1", "generic-uio"});
  EXPECT_EQ(IdentifyIp(rtl, registers_only).Describe(), "ID + VERSION 0x00010000");
  Registers vitis({}, {"covis,fast-accel-1", "generic-uio"});
  EXPECT_THROW(IdentifyIp(vitis, registers_only), DeviceError);
}

TEST(IpIdentity, AnIpWithoutIdRegistersIsCheckedByItsNodeOnly) {
  const IpIdentity dma{0, 0, "AXI DMA", 0, 0, "covis,axi-dma-simple"};
  Registers unnamed({});
  EXPECT_EQ(IdentifyIp(unnamed, dma).Describe(), "unchecked");  // the twin without compatibles: nothing to check
  Registers named({}, {"covis,axi-dma-simple", "generic-uio"});
  EXPECT_TRUE(IdentifyIp(named, dma).by_device_tree);
  Registers swapped({}, {"covis,fast-accel-1", "generic-uio"});
  EXPECT_THROW(IdentifyIp(swapped, dma), DeviceError);
}

TEST(IpIdentity, ParametersComeFromTheRegisterElseTheNode) {
  Registers rtl({{0x48, 1024}}, {"covis,fast-accel-1"}, {{"covis,max-width", 2048}});
  EXPECT_EQ(IpParameter(rtl, 0x48, "covis,max-width", "MAX_WIDTH"), 1024u);  // the register is the build
  Registers vitis({}, {"covis,fast-accel-1"}, {{"covis,max-width", 2048}});
  EXPECT_EQ(IpParameter(vitis, 0x48, "covis,max-width", "MAX_WIDTH"), 2048u);
  Registers neither({}, {"covis,fast-accel-1"}, {{"covis,lanes", 26}});
  try {
    IpParameter(neither, 0x48, "covis,max-width", "MAX_WIDTH");
    FAIL() << "a parameter out of nothing";
  } catch (const DeviceError& e) {
    EXPECT_EQ(std::string(e.what()),
              "x_accel at 0x40000000: the MAX_WIDTH register reads 0 and the device-tree node has no "
              "\"covis,max-width\" property (an IP without parameter registers, a Vitis export, reports its build "
              "parameters through the overlay)");
  }
}

TEST(IpIdentity, DeviceWhereNamesNameAndAddress) {
  Registers a({});
  EXPECT_EQ(DeviceWhere(a), "x_accel at 0x40000000");
}

}  // namespace
}  // namespace covis::drivers
