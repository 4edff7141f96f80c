// The board backend against a fake sysfs/dev tree (regular files for the register map and u-dma-buf, a FIFO for
// the interrupt line).
#include "drivers/device/uio_platform.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <map>
#include <thread>
#include <vector>

#include "drivers/device/axi_dma.h"
#include "drivers/device/ip_identity.h"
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

// A 32-bit word of a fake register file, as "the hardware" sees it.
uint32_t FileWord(const fs::path& file, uint32_t offset) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  uint32_t v = 0xDEAD'BEEF;
  if (fd >= 0) {
    if (::pread(fd, &v, 4, offset) != 4) v = 0xDEAD'BEEF;
    ::close(fd);
  }
  return v;
}

void SetFileWord(const fs::path& file, uint32_t offset, uint32_t value) {
  const int fd = ::open(file.c_str(), O_WRONLY);
  ASSERT_GE(fd, 0) << file;
  ASSERT_EQ(::pwrite(fd, &value, 4, offset), 4);
  ::close(fd);
}

// u-dma-buf's packed sync command as its README spells it: offset << 32 | size (a multiple of 16) | direction << 2
// | 1, written as one number.
std::string SyncCommand(uint64_t offset, uint64_t size, int direction) {
  char text[32];
  std::snprintf(text, sizeof(text), "0x%016llx\n",
                static_cast<unsigned long long>((offset << 32) | size | (static_cast<uint64_t>(direction) << 2) | 1));
  return text;
}

// A FIFO in place of a u-dma-buf trigger attribute: every write the platform makes stays in it, in order, as one
// line (the commands end in a newline, which the kernel's kstrtoull accepts). The test holds it open for reading
// and writing, so the platform's open does not block and the pipe never reports an end between writers.
class CommandFifo {
 public:
  explicit CommandFifo(const fs::path& path) {
    fs::remove(path);
    if (::mkfifo(path.c_str(), 0600) == 0) fd_ = ::open(path.c_str(), O_RDWR | O_NONBLOCK);
  }
  ~CommandFifo() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  std::vector<std::string> Lines() {
    std::string text;
    char chunk[4096];
    ssize_t n;
    while ((n = ::read(fd_, chunk, sizeof(chunk))) > 0) text.append(chunk, static_cast<size_t>(n));
    std::vector<std::string> lines;
    size_t start = 0;
    while (start < text.size()) {
      const size_t end = text.find('\n', start);
      lines.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start + 1));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    return lines;
  }

 private:
  int fd_ = -1;
};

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

TEST(UioPlatform, SysfsValueWithoutLineEndIsBounded) {
  // A --uio-root that is not sysfs: an attribute far longer than a page is refused, not read whole.
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  const fs::path map0 = board.root() / "sys" / "class" / "uio" / "uio0" / "maps" / "map0";
  test::WriteFile(map0 / "size", std::string(1 << 20, '1'));
  UioPlatform platform(board.options());
  const std::string error = ErrorOf([&] { platform.List(); });
  EXPECT_NE(error.find("without a line end"), std::string::npos) << error;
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
  const uint64_t b_offset = b->bus_address() - 0x1F00'0000u;
  b->SyncForDevice();
  EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / "sync_for_device"), SyncCommand(b_offset, 64, 1));
  b->SyncForCpu();
  EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / "sync_for_cpu"), SyncCommand(b_offset, 64, 2));
  // The size field is a multiple of 16: 1000 bytes sync as 1008.
  a->SyncForCpu();
  EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / "sync_for_cpu"), SyncCommand(0, 1008, 2));
  // The range never goes through the separate attributes.
  for (const char* attribute : {"sync_offset", "sync_size", "sync_direction"}) {
    EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / attribute), "") << attribute;
  }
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
  // pread64 / pwrite64: off_t is 32 bits on armhf (no _FILE_OFFSET_BITS=64), too small for these addresses.
  ASSERT_EQ(::pread64(fd, &v, 4, static_cast<off64_t>(addr + offset + 0x10)), 4);
  EXPECT_EQ(v, 0xA5A5'0001u) << "the write did not land at addr + offset + 0x10";
  ASSERT_EQ(::pread64(fd, &v, 4, static_cast<off64_t>(addr + 0x10)), 4);
  EXPECT_EQ(v, 0u) << "the write landed at addr + 0x10, ignoring map0/offset";
  v = 0x4750'3121;
  ASSERT_EQ(::pwrite64(fd, &v, 4, static_cast<off64_t>(addr + offset + 0x20)), 4);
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

// All kernels of an accelerator share one UioPlatform (sw/accel), so two threads can sync buffers of the same
// u-dma-buf at once. Each sync must be one command carrying its own range: the old protocol wrote sync_offset,
// sync_size and sync_direction, then the trigger, and another thread's range could land between those writes.
TEST(UioPlatform, BoardSyncsFromTwoThreadsAreOneCommandEach) {
  FakeBoard board;
  board.AddUdmabuf(0x1F00'0000, 1 << 20);
  CommandFifo to_device(board.udmabuf_sys() / "sync_for_device");
  CommandFifo to_cpu(board.udmabuf_sys() / "sync_for_cpu");
  ASSERT_TRUE(to_device.ok() && to_cpu.ok());
  UioPlatform platform(board.options());
  constexpr int kRounds = 150;
  const size_t sizes[2] = {4096, 96 * 1024};
  std::string expected_device[2], expected_cpu[2];
  std::atomic<int> errors{0};
  auto work = [&](int t) {
    try {
      auto buffer = platform.Allocate(sizes[t], 4096);
      const uint64_t offset = buffer->bus_address() - 0x1F00'0000u;
      expected_device[t] = SyncCommand(offset, sizes[t], 1);
      expected_cpu[t] = SyncCommand(offset, sizes[t], 2);
      for (int i = 0; i < kRounds; ++i) {
        auto scratch = platform.Allocate(64 + 64 * static_cast<size_t>(t), 64);  // the allocator, concurrently
        buffer->SyncForDevice();
        buffer->SyncForCpu();
      }
    } catch (const std::exception&) {
      ++errors;
    }
  };
  std::thread a(work, 0), b(work, 1);
  a.join();
  b.join();
  ASSERT_EQ(errors.load(), 0);
  ASSERT_NE(expected_device[0], expected_device[1]);
  for (auto [fifo, expected] : {std::pair{&to_device, expected_device}, std::pair{&to_cpu, expected_cpu}}) {
    const auto lines = fifo->Lines();
    EXPECT_EQ(lines.size(), 2u * kRounds);
    std::map<std::string, int> seen;
    for (const auto& line : lines) ++seen[line];
    EXPECT_EQ(seen[expected[0]], kRounds) << "buffer of thread 0";
    EXPECT_EQ(seen[expected[1]], kRounds) << "buffer of thread 1";
    EXPECT_EQ(seen.size(), 2u) << "a command that is neither buffer's range: " << (lines.empty() ? "" : lines[0]);
  }
  for (const char* attribute : {"sync_offset", "sync_size", "sync_direction"}) {
    EXPECT_EQ(test::ReadFile(board.udmabuf_sys() / attribute), "") << attribute;
  }
  // Every buffer went back: the whole region is free again.
  EXPECT_EQ(platform.Allocate(1 << 20, 64)->bus_address(), 0x1F00'0000u);
}

// UIO counts interrupt events per open file: one counted before a reset (a transfer that completed after its
// wait timed out) would end the next wait at once. DiscardInterrupts drops what was counted, and only that.
TEST(UioPlatform, BoardDiscardInterruptsDropsTheEventsCountedBefore) {
  FakeBoard board;
  board.AddUio(0, "fast_dma", 0x4001'0000, 0x1'0000);
  UioPlatform platform(board.options());
  auto dev = platform.Open("fast_dma");
  const int fd = ::open(board.irq(0).c_str(), O_WRONLY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  const uint32_t counts[2] = {1, 2};
  ASSERT_EQ(::write(fd, counts, sizeof(counts)), static_cast<ssize_t>(sizeof(counts)));
  dev->DiscardInterrupts();
  EXPECT_FALSE(dev->WaitInterrupt(1ms)) << "a stale event ended the wait";
  dev->DiscardInterrupts();  // nothing pending: returns at once
  ASSERT_EQ(::write(fd, &counts[1], 4), 4);
  EXPECT_TRUE(dev->WaitInterrupt(1000ms)) << "a new event after the discard was lost";
  ::close(fd);
}

// A register access the bus answers with an error is SIGBUS on the board; past the end of a mapped file it is
// SIGBUS here. Either way the driver gets a DeviceError naming the absolute address, and the process lives on.
TEST(UioPlatform, BoardBusErrorOnARegisterIsADeviceErrorNamingTheAddress) {
  FakeBoard board;
  board.AddUio(0, "match_accel", 0x4003'0000, 0x1'0000);
  board.AddUio(1, "match_dma", 0x4004'0000, 0x1'0000);
  UioPlatform platform(board.options());
  auto accel = platform.Open("match_accel");
  auto dma = platform.Open("match_dma");
  accel->Write32(0x10, 7);
  EXPECT_EQ(accel->Read32(0x10), 7u);
  fs::resize_file(board.dev(0), 0);  // every page of the mapping is now past the end of the file
  std::string error = ErrorOf([&] { accel->Read32(0x58); });
  EXPECT_NE(error.find("bus error reading 0x40030058 (match_accel + 0x00000058"), std::string::npos) << error;
  error = ErrorOf([&] { accel->Write32(0x20, 3); });
  EXPECT_NE(error.find("bus error writing 0x00000003 to 0x40030020"), std::string::npos) << error;
  EXPECT_THROW(accel->Read32(0), DeviceError);
  // The other device, on another thread while this one keeps faulting, is unaffected: the guard is per thread.
  std::atomic<bool> stop{false};
  std::atomic<int> faults{0};
  std::thread faulting([&] {
    while (!stop) {
      try {
        accel->Read32(0x14);
      } catch (const DeviceError&) {
        ++faults;
      }
    }
  });
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  uint32_t i = 0;
  for (; faults < 500 && std::chrono::steady_clock::now() < deadline; ++i) {
    dma->Write32(0x28, i);
    ASSERT_EQ(dma->Read32(0x28), i);
  }
  stop = true;
  faulting.join();
  EXPECT_GE(faults.load(), 500);
  EXPECT_GT(i, 0u);
  // The window answers again once the file is back.
  fs::resize_file(board.dev(0), 0x1'0000);
  accel->Write32(0x10, 9);
  EXPECT_EQ(accel->Read32(0x10), 9u);
}

// The handler acts only inside a register access: any other SIGBUS ends the process as it would without it.
TEST(UioPlatformDeathTest, BoardSigbusOutsideARegisterAccessStillEndsTheProcess) {
#if COVIS_TEST_UNDER_EMULATOR
  // Under a user-mode emulator (qemu-arm running the armhf tests) the binary cannot run itself again: without
  // binfmt_misc the kernel does not know an ARM executable. ctest runs every test in a process of its own, so the
  // forked child starts from the same state the re-executed one would.
  GTEST_FLAG_SET(death_test_style, "fast");
#else
  GTEST_FLAG_SET(death_test_style, "threadsafe");
#endif
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  EXPECT_EXIT(
      {
        UioPlatform platform(board.options());
        auto dev = platform.Open("fast_accel");  // installs the handler
        const fs::path file = board.root() / "plain";
        test::SizedFile(file, 4096);
        const int fd = ::open(file.c_str(), O_RDWR);
        auto* p = static_cast<volatile uint32_t*>(::mmap(nullptr, 4096, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0));
        fs::resize_file(file, 0);
        p[1] = 1;
        std::exit(0);
      },
#if defined(__SANITIZE_ADDRESS__)
      // AddressSanitizer's handler was there first: it reports the SIGBUS and exits, as it does without ours.
      testing::ExitedWithCode(1), "AddressSanitizer: BUS");
#else
      testing::KilledBySignal(SIGBUS), "");
#endif
}

// A Vitis export of fast_accel has the hand RTL's register map without ID, VERSION and MAX_WIDTH (those words
// read 0): the node's compatible names it, and its covis,max-width cell gives the parameter.
TEST(UioPlatform, BoardVitisExportIsIdentifiedByItsDeviceTreeNode) {
  FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  board.AddDeviceTreeNode(0, {"covis,fast-accel-1", "generic-uio"}, {{"covis,max-width", 2048}});
  board.AddUio(1, "old_overlay_accel", 0x4003'0000, 0x1'0000);
  board.AddDeviceTreeNode(1, {"generic-uio"}, {});
  UioPlatform platform(board.options());
  auto dev = platform.Open("fast_accel");
  EXPECT_EQ(dev->info().compatible, (std::vector<std::string>{"covis,fast-accel-1", "generic-uio"}));
  EXPECT_EQ(dev->info().properties, (std::map<std::string, uint32_t>{{"covis,max-width", 2048}}));
  EXPECT_EQ(platform.List()[0].compatible, dev->info().compatible);
  const IpIdentity fast{0x38, 0x4641'5354, "FAST", 0x40, 1, "covis,fast-accel-1"};
  const IdentifiedIp vitis = IdentifyIp(*dev, fast);
  EXPECT_TRUE(vitis.by_device_tree);
  EXPECT_FALSE(vitis.by_registers);
  EXPECT_EQ(vitis.version, 0u);
  EXPECT_EQ(IpParameter(*dev, 0x48, "covis,max-width", "MAX_WIDTH"), 2048u);
  // The hand RTL under the same node: both checks pass, and its own register gives the parameter.
  SetFileWord(board.dev(0), 0x38, 0x4641'5354);
  SetFileWord(board.dev(0), 0x40, 0x0001'0002);
  SetFileWord(board.dev(0), 0x48, 1024);
  const IdentifiedIp rtl = IdentifyIp(*dev, fast);
  EXPECT_TRUE(rtl.by_device_tree && rtl.by_registers);
  EXPECT_EQ(rtl.version, 0x0001'0002u);
  EXPECT_EQ(IpParameter(*dev, 0x48, "covis,max-width", "MAX_WIDTH"), 1024u);
  // An export under a node that does not name it cannot be told from an empty slot.
  auto old = platform.Open("old_overlay_accel");
  EXPECT_TRUE(old->info().compatible == std::vector<std::string>{"generic-uio"});
  const std::string error = ErrorOf([&] { IdentifyIp(*old, fast); });
  EXPECT_NE(error.find("does not name the IP"), std::string::npos) << error;
  EXPECT_NE(error.find("\"covis,fast-accel-1\""), std::string::npos) << error;
}

// PG021: writing MM2S_LENGTH starts a transfer; while the previous one has not completed (MM2S_DMASR Idle, bit 1,
// reads 0) the write must not happen. Idle also reads 0 before the first transfer after a reset.
TEST(UioPlatform, BoardMm2sLengthIsNotWrittenWhileTheChannelIsBusy) {
  FakeBoard board;
  board.AddUio(0, "fast_dma", 0x4001'0000, 0x1'0000);
  board.AddUdmabuf(0x1F00'0000, 1 << 20);
  UioPlatform platform(board.options());
  auto dev = platform.Open("fast_dma");
  AxiDma dma(*dev, AxiDmaOptions{}, platform.dma_region());
  auto a = platform.Allocate(4096, 64);
  auto b = platform.Allocate(4096, 64);
  SetFileWord(board.dev(0), dma::kMm2sSr, 0);  // running, not idle: as after a reset, before any transfer
  dma.StartMm2s(*a, 4096);
  EXPECT_EQ(FileWord(board.dev(0), dma::kMm2sLength), 4096u);
  const std::string error = ErrorOf([&] { dma.StartMm2s(*b, 2048); });  // the first is still running
  EXPECT_NE(error.find("MM2S is still busy with the transfer from 0x1f000000"), std::string::npos) << error;
  EXPECT_EQ(FileWord(board.dev(0), dma::kMm2sLength), 4096u) << "LENGTH written while MM2S was busy";
  EXPECT_EQ(FileWord(board.dev(0), dma::kMm2sSa), static_cast<uint32_t>(a->bus_address()));
  EXPECT_THROW(dma.CheckMm2sDone(), DeviceError);  // S2MM done but MM2S not: not a finished run
  SetFileWord(board.dev(0), dma::kMm2sSr, dma::kSrIdle);
  dma.CheckMm2sDone();
  dma.StartMm2s(*b, 2048);
  EXPECT_EQ(FileWord(board.dev(0), dma::kMm2sLength), 2048u);
  EXPECT_EQ(FileWord(board.dev(0), dma::kMm2sSa), static_cast<uint32_t>(b->bus_address()));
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
