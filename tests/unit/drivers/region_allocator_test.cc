#include "drivers/device/region_allocator.h"

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis::drivers {
namespace {

TEST(RegionAllocator, AlignsOnTheBusAndReusesFreedBlocks) {
  RegionAllocator a(0x1000'0020, 1 << 16, "test");
  const uint64_t x = a.Allocate(100, 64);
  EXPECT_EQ((a.base() + x) % 64, 0u);
  const uint64_t y = a.Allocate(100, 4096);
  EXPECT_EQ((a.base() + y) % 4096, 0u);
  EXPECT_GE(y, x + 100);
  EXPECT_EQ(a.blocks_in_use(), 2u);
  a.Free(x);
  EXPECT_EQ(a.Allocate(50, 64), x);  // first fit
  EXPECT_EQ(a.bytes_in_use(), 150u);
}

TEST(RegionAllocator, FullRegionIsADeviceErrorWithTheSizes) {
  RegionAllocator a(0, 1024, "of the test");
  a.Allocate(1000, 8);
  try {
    a.Allocate(100, 8);
    FAIL();
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("1024 bytes"), std::string::npos) << e.what();
  }
  EXPECT_THROW(a.Free(12345), std::logic_error);
  EXPECT_THROW(a.Allocate(8, 3), std::invalid_argument);
}

}  // namespace
}  // namespace covis::drivers
