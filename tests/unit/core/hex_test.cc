#include "drivers/device/hex.h"

#include <gtest/gtest.h>

namespace covis {
namespace {

TEST(Hex, PadsToEightDigitsByDefault) {
  EXPECT_EQ(Hex(0x1F), "0x0000001f");
  EXPECT_EQ(Hex(0x4641'5354), "0x46415354");
  EXPECT_EQ(Hex(0), "0x00000000");
}

TEST(Hex, NeverCutsAWideValue) {
  EXPECT_EQ(Hex(0x1'2345'6789ull), "0x123456789");
  EXPECT_EQ(Hex(~0ull), "0xffffffffffffffff");
}

TEST(Hex, MinDigitsOneIsThePlainSpelling) {
  EXPECT_EQ(Hex(0x1F, 1), "0x1f");
  EXPECT_EQ(Hex(0, 1), "0x0");
}

}  // namespace
}  // namespace covis
