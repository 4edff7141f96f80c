#include "drivers/device/ip_identity.h"

#include <gtest/gtest.h>

#include <map>
#include <utility>

#include "sw/core/error.h"

namespace covis::drivers {
namespace {

// A register window that answers fixed values.
class Registers : public Device {
 public:
  explicit Registers(std::map<uint32_t, uint32_t> values) : values_(std::move(values)) {
    info_ = {"x_accel", 0x4000'0000, 0x1'0000, "test"};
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

const IpIdentity kIp{0x10, 0x4641'5354, "FAST", 0x14, 1};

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

TEST(IpIdentity, DeviceWhereNamesNameAndAddress) {
  Registers a({});
  EXPECT_EQ(DeviceWhere(a), "x_accel at 0x40000000");
}

}  // namespace
}  // namespace covis::drivers
