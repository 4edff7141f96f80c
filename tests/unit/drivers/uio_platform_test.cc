// The board backend against a fake sysfs/dev tree (regular files for the register map and u-dma-buf, a FIFO for
// the interrupt line).
#include "drivers/device/uio_platform.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>

#include "sw/core/error.h"
#include "tests/unit/drivers/fake_board.h"

namespace covis::drivers {
namespace {

using namespace std::chrono_literals;
using test::FakeBoard;
namespace fs = std::filesystem;

size_t OpenFds() {
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator("/proc/self/fd")) ++n;
  return n;
}

template <typename F>
std::string ErrorOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(UioPlatform, DiscoversDevicesByName) {
  FakeBoard board;
  board.AddUio(0, "fast_dma", 0x4001'0000, 0x1'0000);
  board.AddUio(3, "fast_accel", 0x4000'0000, 0x1'0000);
  UioPlatform platform(board.options());
  const auto list = platform.List();
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].name, "fast_accel");  // sorted by address
  EXPECT_EQ(list[0].base_address, 0x4000'0000u);
  EXPECT_EQ(list[0].window_size, 0x1'0000u);
  EXPECT_NE(list[0].location.find("uio3"), std::string::npos);
  EXPECT_TRUE(UioDevicePresent(board.options(), "fast_accel"));
  EXPECT_FALSE(UioDevicePresent(board.options(), "orb_accel"));
  const std::string error = ErrorOf([&] { platform.Open("orb_accel"); });
  EXPECT_NE(error.find("orb_accel"), std::string::npos) << error;
  EXPECT_NE(error.find("fast_accel"), std::string::npos) << error;  // lists what it found
}

TEST(UioPlatform, NoUioAtAllSaysSo) {
  FakeBoard board;
  UioOptions o = board.options();
  o.sysfs_root = (board.root() / "nonexistent").string();
  UioPlatform platform(o);
  EXPECT_TRUE(platform.List().empty());
  EXPECT_FALSE(UioDevicePresent(o, "fast_accel"));
  EXPECT_NE(ErrorOf([&] { platform.Open("fast_accel"); }).find("is the overlay loaded"), std::string::npos);
}

TEST(UioPlatform, RegistersGoThroughTheMapping) {
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  UioPlatform platform(board.options());
  auto dev = platform.Open("fast_accel");
  dev->Write32(0x10, 0xCAFEF00D);
  // The file behind the mapping sees the write...
  const int fd = ::open(board.dev(0).c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  uint32_t v = 0;
  ASSERT_EQ(::pread(fd, &v, 4, 0x10), 4);
  EXPECT_EQ(v, 0xCAFEF00Du);
  // ...and a value "the hardware" puts there is read back.
  v = 0x46415354;
  ASSERT_EQ(::pwrite(fd, &v, 4, 0x38), 4);
  ::close(fd);
  EXPECT_EQ(dev->Read32(0x38), 0x46415354u);
  EXPECT_THROW(dev->Read32(0x1'0000), InputError);
  EXPECT_THROW(dev->Write32(0x2, 1), InputError);
}

TEST(UioPlatform, InterruptWaitTimesOutAndSeesAnInterrupt) {
  FakeBoard board;
  board.AddUio(0, "fast_dma", 0x4001'0000, 0x1'0000);
  UioPlatform platform(board.options());
  auto dev = platform.Open("fast_dma");
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(dev->WaitInterrupt(20ms));
  EXPECT_GE(std::chrono::steady_clock::now() - start, 15ms);
  // The "kernel" reports one interrupt: a 4-byte count on the UIO file.
  const int fd = ::open(board.irq(0).c_str(), O_WRONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  const uint32_t count = 1;
  ASSERT_EQ(::write(fd, &count, 4), 4);
  EXPECT_TRUE(dev->WaitInterrupt(1000ms));
  EXPECT_FALSE(dev->WaitInterrupt(1ms));  // consumed
  ::close(fd);
  // Re-enabling writes a 32-bit 1 to the UIO file.
  dev->EnableInterrupt();
  const std::string enable = test::ReadFile(board.irq(0).string() + ".enable");
  ASSERT_EQ(enable.size(), 4u);
  uint32_t one = 0;
  std::memcpy(&one, enable.data(), 4);
  EXPECT_EQ(one, 1u);
}

TEST(UioPlatform, MissingDeviceNodeNamesTheFile) {
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  fs::remove(board.dev(0));
  UioPlatform platform(board.options());
  const std::string error = ErrorOf([&] { platform.Open("fast_accel"); });
  EXPECT_NE(error.find(board.dev(0).string()), std::string::npos) << error;
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;
}

TEST(UioPlatform, UnopenableDeviceNodeNamesTheFile) {
  // Tests usually run as root, where chmod 000 does not stop open(); a directory in place of the device node is
  // unopenable for everyone. As non-root, chmod 000 is tested as well.
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  fs::remove(board.dev(0));
  fs::create_directory(board.dev(0));
  UioPlatform platform(board.options());
  std::string error = ErrorOf([&] { platform.Open("fast_accel"); });
  EXPECT_NE(error.find(board.dev(0).string()), std::string::npos) << error;
  EXPECT_NE(error.find("Is a directory"), std::string::npos) << error;
  if (::geteuid() != 0) {
    fs::remove(board.dev(0));
    test::SizedFile(board.dev(0), 0x1'0000);
    fs::permissions(board.dev(0), fs::perms::none);
    error = ErrorOf([&] { platform.Open("fast_accel"); });
    EXPECT_NE(error.find("Permission denied"), std::string::npos) << error;
  }
}

TEST(UioPlatform, MissingMapOrBadSysfsValueIsClear) {
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  const fs::path map0 = board.root() / "sys" / "class" / "uio" / "uio0" / "maps" / "map0";
  test::WriteFile(map0 / "size", "lots\n");
  UioPlatform platform(board.options());
  std::string error = ErrorOf([&] { platform.List(); });
  EXPECT_NE(error.find((map0 / "size").string()), std::string::npos) << error;
  fs::remove_all(board.root() / "sys" / "class" / "uio" / "uio0" / "maps");
  error = ErrorOf([&] { platform.Open("fast_accel"); });
  EXPECT_NE(error.find("reg property"), std::string::npos) << error;
}

TEST(UioPlatform, BuffersComeFromUdmabufWithSync) {
  FakeBoard board;
  board.AddUdmabuf(0x1F00'0000, 1 << 20);
  UioPlatform platform(board.options());
  EXPECT_EQ(platform.dma_region().bus_base, 0x1F00'0000u);
  EXPECT_EQ(platform.dma_region().size, 1u << 20);
  auto a = platform.Allocate(1000, 64);
  auto b = platform.Allocate(64, 4096);
  EXPECT_EQ(a->bus_address(), 0x1F00'0000u);
  EXPECT_EQ(b->bus_address() % 4096, 0u);
  std::memset(b->data(), 0x5A, 64);
  b->SyncForDevice();
  EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / "sync_direction"), "1");
  EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / "sync_size"), "64");
  EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / "sync_offset"), std::to_string(b->bus_address() - 0x1F00'0000u));
  EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / "sync_for_device"), "1");
  b->SyncForCpu();
  EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / "sync_direction"), "2");
  // The CPU view is the file (the physical memory on a board).
  const std::string dev = test::ReadFile(board.root() / "dev" / "udmabuf0");
  EXPECT_EQ(static_cast<uint8_t>(dev[b->bus_address() - 0x1F00'0000u]), 0x5A);
  EXPECT_THROW(platform.Allocate(2 << 20, 64), DeviceError);
}

TEST(UioPlatform, MissingUdmabufNamesTheFile) {
  FakeBoard board;
  UioPlatform platform(board.options());
  std::string error = ErrorOf([&] { platform.Allocate(64, 64); });
  EXPECT_NE(error.find("u-dma-buf/udmabuf0"), std::string::npos) << error;
  board.AddUdmabuf(0x1F00'0000, 1 << 20);
  fs::remove(board.root() / "dev" / "udmabuf0");
  error = ErrorOf([&] { platform.Allocate(64, 64); });
  EXPECT_NE(error.find((board.root() / "dev" / "udmabuf0").string()), std::string::npos) << error;
}

TEST(UioPlatform, ThousandOpenCloseCyclesLeakNothing) {
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  board.AddUio(1, "fast_dma", 0x4001'0000, 0x1'0000);
  board.AddUdmabuf(0x1F00'0000, 1 << 20);
  const size_t fds = OpenFds();
  for (int i = 0; i < 1000; ++i) {
    UioPlatform platform(board.options());
    auto accel = platform.Open("fast_accel");
    auto dma = platform.Open("fast_dma");
    auto buffer = platform.Allocate(4096, 64);
    accel->Write32(0, static_cast<uint32_t>(i));
    buffer->data()[0] = static_cast<uint8_t>(i);
    EXPECT_FALSE(dma->WaitInterrupt(0us));
    // A failing open in between must not leak either.
    EXPECT_THROW(platform.Open("missing"), DeviceError);
  }
  EXPECT_EQ(OpenFds(), fds);
}

TEST(UioPlatform, DevMemFallbackMapsThePhysicalAddress) {
  // use_devmem: the registers come from <dev_root>/mem at the address sysfs reports (map0/addr + offset), not the UIO
  // node's mapping; the UIO node still carries the interrupt.
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  board.AddDevMem(0x4001'0000);
  UioOptions o = board.options();
  o.use_devmem = true;
  UioPlatform platform(o);
  auto dev = platform.Open("fast_accel");
  dev->Write32(0x10, 0x1234'5678);
  const int fd = ::open(board.devmem().c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  uint32_t v = 0;
  ASSERT_EQ(::pread(fd, &v, 4, 0x4000'0010), 4);
  EXPECT_EQ(v, 0x1234'5678u);
  v = 0x4D41'5443;
  ASSERT_EQ(::pwrite(fd, &v, 4, 0x4000'0058), 4);
  ::close(fd);
  EXPECT_EQ(dev->Read32(0x58), 0x4D41'5443u);
  // The UIO node's own mapping was not written.
  const int uio = ::open(board.dev(0).c_str(), O_RDONLY);
  ASSERT_GE(uio, 0);
  ASSERT_EQ(::pread(uio, &v, 4, 0x10), 4);
  ::close(uio);
  EXPECT_EQ(v, 0u);
  EXPECT_FALSE(dev->WaitInterrupt(0us));
}

TEST(UioPlatform, BoardDevMemMapsAddrPlusOffsetAboveTwoGiB) {
  // M_AXI_GP1 starts at 0x8000_0000, past a 32-bit off_t. uio_pdrv_genirq reports the page of a window in
  // map0/addr and the window's place inside it in map0/offset: the registers are at addr + offset.
  FakeBoard board;
  const uint64_t page = static_cast<uint64_t>(::sysconf(_SC_PAGESIZE));
  const uint64_t addr = 0x8000'0000 + 4 * page;
  const uint64_t offset = page / 4;
  board.AddUio(0, "gp1_accel", addr, page, offset);
  board.AddDevMem(addr + 2 * page);
  UioOptions o = board.options();
  o.use_devmem = true;
  UioPlatform platform(o);
  auto dev = platform.Open("gp1_accel");
  dev->Write32(0x10, 0xA5A5'0001);
  const int fd = ::open(board.devmem().c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  uint32_t v = 0;
  ASSERT_EQ(::pread(fd, &v, 4, static_cast<off_t>(addr + offset + 0x10)), 4);
  EXPECT_EQ(v, 0xA5A5'0001u) << "the write did not land at addr + offset + 0x10";
  ASSERT_EQ(::pread(fd, &v, 4, static_cast<off_t>(addr + 0x10)), 4);
  EXPECT_EQ(v, 0u) << "the write landed at addr + 0x10, ignoring map0/offset";
  v = 0x4750'3121;
  ASSERT_EQ(::pwrite(fd, &v, 4, static_cast<off_t>(addr + offset + 0x20)), 4);
  ::close(fd);
  EXPECT_EQ(dev->Read32(0x20), 0x4750'3121u);
}

TEST(UioPlatform, DevMemFallbackWithoutDevMemNamesTheFile) {
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  UioOptions o = board.options();
  o.use_devmem = true;
  UioPlatform platform(o);
  const std::string error = ErrorOf([&] { platform.Open("fast_accel"); });
  EXPECT_NE(error.find(board.devmem().string()), std::string::npos) << error;
  EXPECT_NE(error.find("needs root"), std::string::npos) << error;
}

TEST(UioPlatform, ThousandDevMemOpenCloseCyclesLeakNothing) {
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  board.AddDevMem(0x4001'0000);
  UioOptions o = board.options();
  o.use_devmem = true;
  const size_t fds = OpenFds();
  for (int i = 0; i < 1000; ++i) {
    UioPlatform platform(o);
    auto accel = platform.Open("fast_accel");
    accel->Write32(0, static_cast<uint32_t>(i));
  }
  EXPECT_EQ(OpenFds(), fds);
}

TEST(UioPlatform, ThousandBufferCyclesReturnTheWholeRegion) {
  // Every buffer goes back to the u-dma-buf region when it is destroyed: after 1000 rounds of allocations the
  // whole region can be handed out again in one piece.
  FakeBoard board;
  board.AddUdmabuf(0x1F00'0000, 1 << 20);
  UioPlatform platform(board.options());
  for (int i = 0; i < 1000; ++i) {
    auto a = platform.Allocate(4096 + static_cast<size_t>(i), 64);
    auto b = platform.Allocate(256 * 1024, 4096);
    a->SyncForDevice();
    b->SyncForCpu();
  }
  auto whole = platform.Allocate(1 << 20, 64);
  EXPECT_EQ(whole->bus_address(), 0x1F00'0000u);
  EXPECT_THROW(platform.Allocate(64, 64), DeviceError);
}

TEST(UioPlatform, OptionsAreChecked) {
  UioOptions o;
  o.udmabuf = "../etc";
  EXPECT_THROW(UioPlatform{o}, InputError);
  o = UioOptions{};
  o.sysfs_root = "";
  EXPECT_THROW(UioPlatform{o}, InputError);
}

}  // namespace
}  // namespace covis::drivers
