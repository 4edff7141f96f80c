#include "drivers/device/uio_platform.h"

#include <fcntl.h>
#include <poll.h>
#include <setjmp.h>
#include <signal.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"
#include "drivers/device/region_allocator.h"

namespace covis::drivers {

namespace fs = std::filesystem;

namespace {

std::string Errno(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

// A sysfs attribute is at most a page; more means --uio-root points at something that is not sysfs.
constexpr std::size_t kMaxSysfsBytes = 4096;

// The first `limit` bytes of `path` and whether it held more.
std::string ReadBounded(std::ifstream& in, std::size_t limit, bool* more) {
  std::string bytes(limit, '\0');
  in.read(bytes.data(), static_cast<std::streamsize>(limit));
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  *more = in.peek() != std::char_traits<char>::eof();
  return bytes;
}

std::string ReadLine(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DeviceError("cannot read " + path.string() + ": " + std::strerror(errno));
  bool more = false;
  const std::string bytes = ReadBounded(in, kMaxSysfsBytes, &more);
  const std::size_t end = bytes.find('\n');
  if (end == std::string::npos && more) {
    throw DeviceError(path.string() + " holds more than " + std::to_string(kMaxSysfsBytes) + " bytes without a line end; not a sysfs attribute");
  }
  return bytes.substr(0, end);
}

uint64_t ReadNumber(const fs::path& path) {
  const std::string text = ReadLine(path);
  errno = 0;
  char* end = nullptr;
  const unsigned long long v = std::strtoull(text.c_str(), &end, 0);
  if (text.empty() || errno != 0 || (*end != '\0' && *end != '\n' && *end != ' ')) {
    throw DeviceError(path.string() + " holds '" + text + "', not a number");
  }
  return v;
}

// <uioN>/device/of_node holds one file per property of the node, as the flattened tree stores it: strings
// NUL-terminated one after the other, cells as big-endian 32-bit words.
std::vector<std::string> ReadStringList(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  bool more = false;
  const std::string bytes = ReadBounded(in, kMaxSysfsBytes, &more);
  if (more) throw DeviceError(path.string() + " holds more than " + std::to_string(kMaxSysfsBytes) + " bytes; not a device-tree property");
  std::vector<std::string> strings;
  size_t start = 0;
  while (start < bytes.size()) {
    size_t end = bytes.find('\0', start);
    if (end == std::string::npos) end = bytes.size();
    if (end > start) strings.push_back(bytes.substr(start, end - start));
    start = end + 1;
  }
  return strings;
}

// The vendor properties ("covis,max-width") of one cell; the node's other properties (reg, interrupts, name...)
// have no comma or another size.
std::map<std::string, uint32_t> ReadOneCellProperties(const fs::path& of_node) {
  std::map<std::string, uint32_t> properties;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(of_node, ec)) {
    const std::string name = entry.path().filename().string();
    if (name.find(',') == std::string::npos || !entry.is_regular_file(ec) || entry.file_size(ec) != 4) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    unsigned char cell[4];
    if (!in.read(reinterpret_cast<char*>(cell), 4)) continue;
    properties[name] = (uint32_t{cell[0]} << 24) | (uint32_t{cell[1]} << 16) | (uint32_t{cell[2]} << 8) | cell[3];
  }
  return properties;
}

void WriteText(const fs::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) throw DeviceError(Errno("cannot open", path.string()));
  const ssize_t n = ::write(fd, text.data(), text.size());
  const int saved = errno;
  ::close(fd);
  errno = saved;
  if (n != static_cast<ssize_t>(text.size())) throw DeviceError(Errno("cannot write", path.string()));
}

// A file descriptor that closes itself.
class Fd {
 public:
  Fd() = default;
  explicit Fd(int fd) : fd_(fd) {}
  Fd(Fd&& o) noexcept : fd_(std::exchange(o.fd_, -1)) {}
  Fd& operator=(Fd&& o) noexcept {
    if (this != &o) {
      reset();
      fd_ = std::exchange(o.fd_, -1);
    }
    return *this;
  }
  ~Fd() { reset(); }
  int get() const { return fd_; }
  void reset() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
};

Fd OpenOrThrow(const std::string& path, int flags, const std::string& why) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) {
    throw DeviceError(Errno("cannot open", path) + " (" + why + ")");
  }
  return Fd(fd);
}

// Physical addresses from 0x8000_0000 (M_AXI_GP1) do not fit the 32-bit off_t of an armhf build without
// _FILE_OFFSET_BITS=64, so file offsets are off64_t and go through mmap64.
static_assert(sizeof(off64_t) == 8, "mmap offsets need 64 bits");

// A mapping that unmaps itself.
struct Mapping {
  void* base = MAP_FAILED;
  size_t length = 0;
  Mapping() = default;
  Mapping(const Mapping&) = delete;
  Mapping& operator=(const Mapping&) = delete;
  ~Mapping() {
    if (base != MAP_FAILED) ::munmap(base, length);
  }
  void Map(int fd, size_t bytes, uint64_t offset, const std::string& path) {
    base = ::mmap64(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED, fd, static_cast<off64_t>(offset));
    if (base == MAP_FAILED) throw DeviceError(Errno("cannot mmap " + std::to_string(bytes) + " bytes of", path));
    length = bytes;
  }
};

struct UioNode {
  std::string uio;    // "uio3"
  fs::path sysfs;     // <root>/class/uio/uio3
  DeviceInfo info;
  uint64_t map_offset = 0;  // offset of the registers inside the first mapped page
};

std::vector<UioNode> Scan(const UioOptions& options) {
  std::vector<UioNode> nodes;
  const fs::path dir = fs::path(options.sysfs_root) / "class" / "uio";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return nodes;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const fs::path name_file = entry.path() / "name";
    if (!fs::exists(name_file, ec)) continue;
    UioNode node;
    node.uio = entry.path().filename().string();
    node.sysfs = entry.path();
    node.info.name = ReadLine(name_file);
    node.info.location = entry.path().string();
    const fs::path map0 = entry.path() / "maps" / "map0";
    if (fs::exists(map0 / "addr", ec)) {
      node.info.base_address = ReadNumber(map0 / "addr");
      node.info.window_size = ReadNumber(map0 / "size");
      node.map_offset = fs::exists(map0 / "offset", ec) ? ReadNumber(map0 / "offset") : 0;
    }
    const fs::path of_node = entry.path() / "device" / "of_node";
    if (fs::is_directory(of_node, ec)) {
      node.info.compatible = ReadStringList(of_node / "compatible");
      node.info.properties = ReadOneCellProperties(of_node);
    }
    nodes.push_back(std::move(node));
  }
  std::sort(nodes.begin(), nodes.end(), [](const UioNode& a, const UioNode& b) { return a.info.base_address < b.info.base_address; });
  return nodes;
}

// A register access the bus answers with an error (SLVERR or DECERR on GP0: no slave at that address, an IP
// whose clock is off...) is an external abort, which Linux turns into SIGBUS for the thread (BUS_OBJERR); an
// access past the end of a mapped file is one too (BUS_ADRERR). Left alone it kills the process; here it becomes
// the DeviceError that device.h promises. The handler is installed once for the process, because installing and
// restoring it around every access would race between threads; it acts only when the faulting thread is inside a
// guarded access (a thread-local jump target) and hands any other SIGBUS to the disposition that was there before.
// SA_NODEFER leaves SIGBUS unblocked while the handler runs, so leaving it by siglongjmp needs no saved signal mask
// (sigsetjmp(..., 0): no system call per access).
thread_local sigjmp_buf* volatile bus_error_target = nullptr;
struct sigaction previous_sigbus_action;

void OnSigbus(int signal, siginfo_t* info, void* context) {
  if (sigjmp_buf* target = bus_error_target) siglongjmp(*target, 1);
  const struct sigaction& previous = previous_sigbus_action;
  if ((previous.sa_flags & SA_SIGINFO) && previous.sa_sigaction) {
    previous.sa_sigaction(signal, info, context);
    return;
  }
  if (!(previous.sa_flags & SA_SIGINFO) && previous.sa_handler != SIG_DFL && previous.sa_handler != SIG_IGN) {
    previous.sa_handler(signal);
    return;
  }
  // The default action: a fault repeats when the faulting instruction runs again, a sent signal is sent again.
  ::sigaction(SIGBUS, &previous, nullptr);
  if (info == nullptr || info->si_code <= 0) ::raise(signal);
}

void InstallBusErrorHandler() {
  static std::once_flag once;
  std::call_once(once, [] {
    struct sigaction action {};
    action.sa_sigaction = OnSigbus;
    action.sa_flags = SA_SIGINFO | SA_NODEFER;
    sigemptyset(&action.sa_mask);
    if (::sigaction(SIGBUS, &action, &previous_sigbus_action) != 0) {
      throw DeviceError(std::string("cannot install the SIGBUS handler for register accesses: ") + std::strerror(errno));
    }
  });
}

// Runs `access`; false when it raised SIGBUS.
template <typename Access>
bool WithoutBusError(Access&& access) {
  sigjmp_buf target;
  sigjmp_buf* const outer = bus_error_target;
  if (sigsetjmp(target, 0) != 0) {
    bus_error_target = outer;
    return false;
  }
  bus_error_target = &target;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  access();
  std::atomic_signal_fence(std::memory_order_seq_cst);
  bus_error_target = outer;
  return true;
}

// A write's external abort is imprecise on the Cortex-A9: it arrives when the write response does. Waiting for
// it here keeps it inside the guarded access.
inline void WaitForTheWriteResponse() {
#if defined(__arm__) || defined(__aarch64__)
  __asm__ __volatile__("dsb sy" ::: "memory");
#endif
}

class UioDevice final : public Device {
 public:
  UioDevice(const UioOptions& options, UioNode node) : node_(std::move(node)) {
    if (node_.info.window_size == 0) {
      throw DeviceError(node_.sysfs.string() + "/maps/map0 is missing: the device-tree node of '" + node_.info.name +
                        "' needs a reg property");
    }
    const long page = ::sysconf(_SC_PAGESIZE);
    const std::string dev = (fs::path(options.dev_root) / node_.uio).string();
    const size_t length = ((node_.map_offset + node_.info.window_size + page - 1) / page) * page;
    if (options.use_devmem) {
      const std::string mem = (fs::path(options.dev_root) / "mem").string();
      mem_fd_ = OpenOrThrow(mem, O_RDWR | O_SYNC | O_LARGEFILE, "register access through /dev/mem needs root");
      // uio_pdrv_genirq reports the page the registers start in (map0/addr) and their place in it (map0/offset).
      const uint64_t registers = node_.info.base_address + node_.map_offset;
      const uint64_t page_base = registers & ~static_cast<uint64_t>(page - 1);
      const size_t span = ((registers - page_base + node_.info.window_size + page - 1) / page) * page;
      map_.Map(mem_fd_.get(), span, page_base, mem);
      regs_ = static_cast<uint8_t*>(map_.base) + (registers - page_base);
    }
    irq_path_ = dev;
    dev_fd_ = OpenOrThrow(dev, O_RDWR, "UIO device of '" + node_.info.name + "'");
    if (!options.use_devmem) {
      map_.Map(dev_fd_.get(), length, 0, dev);  // map 0 lives at offset 0 * page size
      regs_ = static_cast<uint8_t*>(map_.base) + node_.map_offset;
    }
    if (!options.fake_irq_dir.empty()) {
      irq_path_ = (fs::path(options.fake_irq_dir) / node_.uio).string();
      irq_fd_ = OpenOrThrow(irq_path_, O_RDWR | O_NONBLOCK, "fake interrupt FIFO");
      enable_fd_ = OpenOrThrow(irq_path_ + ".enable", O_WRONLY | O_APPEND, "fake interrupt enable file");
    }
    InstallBusErrorHandler();
  }

  const DeviceInfo& info() const override { return node_.info; }

  uint32_t Read32(uint32_t offset) override {
    Check(offset);
    volatile const uint32_t* const reg = reinterpret_cast<volatile const uint32_t*>(regs_ + offset);
    uint32_t value = 0;
    if (!WithoutBusError([&] { value = *reg; })) throw BusError("reading", offset);
    return value;
  }

  void Write32(uint32_t offset, uint32_t value) override {
    Check(offset);
    volatile uint32_t* const reg = reinterpret_cast<volatile uint32_t*>(regs_ + offset);
    if (!WithoutBusError([&] {
          *reg = value;
          WaitForTheWriteResponse();
        })) {
      throw BusError("writing " + Hex(value) + " to", offset);
    }
  }

  void EnableInterrupt() override {
    const uint32_t one = 1;
    const int fd = enable_fd_.get() >= 0 ? enable_fd_.get() : dev_fd_.get();
    if (::write(fd, &one, sizeof(one)) != sizeof(one)) {
      throw DeviceError(Errno("cannot re-enable the interrupt through", irq_path_) +
                        " (does the device-tree node have an interrupts property?)");
    }
  }

  bool WaitInterrupt(std::chrono::microseconds timeout) override {
    const int ms = timeout.count() <= 0 ? 0 : static_cast<int>(std::max<int64_t>(1, (timeout.count() + 999) / 1000));
    if (!Pending(ms)) return false;
    ReadEventCount();
    return true;
  }

  // Reads while poll says an event is pending. On a board one read takes every event counted so far (the count
  // is the kernel's and the line stays masked until EnableInterrupt), so the loop ends after one; the fake's FIFO
  // holds one word per event. The bound keeps a source that never stops from holding the caller.
  void DiscardInterrupts() override {
    for (int i = 0; i < 1024 && Pending(0); ++i) ReadEventCount();
  }

 private:
  int irq_fd() const { return irq_fd_.get() >= 0 ? irq_fd_.get() : dev_fd_.get(); }

  bool Pending(int timeout_ms) const {
    pollfd p{irq_fd(), POLLIN, 0};
    int r;
    do {
      r = ::poll(&p, 1, timeout_ms);
    } while (r < 0 && errno == EINTR);
    if (r < 0) throw DeviceError(Errno("poll failed on", irq_path_));
    if (r > 0 && !(p.revents & POLLIN)) {
      throw DeviceError("poll reports an error on " + irq_path_ + " (does the device-tree node have an interrupts property?)");
    }
    return r > 0;
  }

  void ReadEventCount() const {
    uint32_t count = 0;
    const ssize_t n = ::read(irq_fd(), &count, sizeof(count));
    if (n != sizeof(count)) {
      throw DeviceError(Errno("short read of the interrupt count from", irq_path_));
    }
  }

  DeviceError BusError(const std::string& what, uint32_t offset) const {
    const uint64_t address = node_.info.base_address + node_.map_offset + offset;
    return DeviceError("bus error " + what + " " + Hex(address) + " (" + node_.info.name + " + " + Hex(offset) +
                       ", " + node_.sysfs.string() + "): the register window did not answer (no bitstream or "
                       "clock, an address without a slave, or a mapping past the window)");
  }

  void Check(uint32_t offset) const {
    if (offset % 4 != 0 || offset >= node_.info.window_size) {
      throw InputError("register offset " + Hex(offset) + " of " + node_.info.name + " is not a 4-aligned offset inside its " +
                       Hex(node_.info.window_size) + "-byte window (" + node_.sysfs.string() + ")");
    }
  }

  UioNode node_;
  Fd dev_fd_, mem_fd_, irq_fd_, enable_fd_;
  Mapping map_;
  uint8_t* regs_ = nullptr;
  std::string irq_path_;
};

}  // namespace

// The u-dma-buf of one platform, shared by its buffers. Every kernel of an accelerator allocates from the one
// platform (sw/accel), possibly from several threads: one lock covers the allocator and the cache maintenance.
struct UioPlatform::DmaMemory {
  fs::path sysfs;
  std::string dev;
  Fd fd;
  Mapping map;
  uint64_t phys = 0;
  uint64_t size = 0;
  std::mutex mutex;
  std::unique_ptr<RegionAllocator> allocator;
};

namespace {

// u-dma-buf's sync command, one write to sync_for_device or sync_for_cpu that carries the range and the direction
// (README, "sync_for_cpu" / "sync_for_device"): bits 63..32 the offset into the buffer, bits 31..4 the size (a
// multiple of 16), bits 3..2 the direction (1 = DMA_TO_DEVICE, 2 = DMA_FROM_DEVICE), bit 0 set. The four-write
// protocol (sync_offset, sync_size, sync_direction, then the trigger) leaves the range in the driver between the
// writes, where a sync of another buffer can replace it. The range widens to 16-byte boundaries (the kernel syncs
// whole cache lines anyway).
std::string SyncCommand(uint64_t offset, uint64_t bytes, int direction, uint64_t region_size, const std::string& dev) {
  const uint64_t first = offset & ~uint64_t{15};
  const uint64_t end = std::min(region_size, (offset + bytes + 15) & ~uint64_t{15});
  const uint64_t size = end - first;
  if (first > 0xFFFF'FFFFu || size > 0xFFFF'FFF0u) {
    throw DeviceError(dev + ": sync range " + Hex(offset) + "+" + std::to_string(bytes) +
                      " does not fit u-dma-buf's sync command (32-bit offset and size)");
  }
  const uint64_t command = (first << 32) | (size & 0xFFFF'FFF0u) | (static_cast<uint64_t>(direction) << 2) | 1u;
  return Hex(command, 16) + "\n";
}

class UioBuffer final : public DmaBuffer {
 public:
  UioBuffer(std::shared_ptr<UioPlatform::DmaMemory> memory, uint64_t offset, size_t bytes)
      : memory_(std::move(memory)), offset_(offset), bytes_(bytes) {}
  ~UioBuffer() override {
    std::lock_guard<std::mutex> lock(memory_->mutex);
    memory_->allocator->Free(offset_);
  }
  uint8_t* data() override { return static_cast<uint8_t*>(memory_->map.base) + offset_; }
  uint64_t bus_address() const override { return memory_->phys + offset_; }
  size_t size() const override { return bytes_; }
  void SyncForDevice() override { Sync(1, "sync_for_device"); }
  void SyncForCpu() override { Sync(2, "sync_for_cpu"); }

 private:
  void Sync(int direction, const char* trigger) {
    const std::string command = SyncCommand(offset_, bytes_, direction, memory_->size, memory_->dev);
    std::lock_guard<std::mutex> lock(memory_->mutex);
    WriteText(memory_->sysfs / trigger, command);
  }
  std::shared_ptr<UioPlatform::DmaMemory> memory_;
  uint64_t offset_;
  size_t bytes_;
};

}  // namespace

void UioOptions::Check() const {
  if (sysfs_root.empty()) throw InputError("UIO sysfs root must not be empty");
  if (dev_root.empty()) throw InputError("UIO /dev root must not be empty");
  if (udmabuf.empty() || udmabuf.find('/') != std::string::npos) {
    throw InputError("u-dma-buf name '" + udmabuf + "' must be a plain name like udmabuf0");
  }
}

bool UioDevicePresent(const UioOptions& options, const std::string& name) {
  try {
    for (const auto& node : Scan(options)) {
      if (node.info.name == name) return true;
    }
  } catch (const DeviceError&) {
  }
  return false;
}

UioPlatform::UioPlatform(const UioOptions& options) : options_(options) { options_.Check(); }
UioPlatform::~UioPlatform() = default;

std::vector<DeviceInfo> UioPlatform::List() const {
  std::vector<DeviceInfo> list;
  for (auto& node : Scan(options_)) list.push_back(node.info);
  return list;
}

std::unique_ptr<Device> UioPlatform::Open(const std::string& device_name) {
  const auto nodes = Scan(options_);
  for (const auto& node : nodes) {
    if (node.info.name == device_name) return std::make_unique<UioDevice>(options_, node);
  }
  std::string names;
  for (const auto& node : nodes) names += (names.empty() ? "" : ", ") + node.info.name;
  throw DeviceError("no UIO device named '" + device_name + "' under " +
                    (fs::path(options_.sysfs_root) / "class" / "uio").string() +
                    (names.empty() ? " (no UIO devices at all: is the overlay loaded?)" : " (found: " + names + ")"));
}

std::shared_ptr<UioPlatform::DmaMemory> UioPlatform::Memory() const {
  std::lock_guard<std::mutex> lock(memory_mutex_);
  if (memory_) return memory_;
  auto memory = std::make_shared<DmaMemory>();
  memory->sysfs = fs::path(options_.sysfs_root) / "class" / "u-dma-buf" / options_.udmabuf;
  memory->dev = (fs::path(options_.dev_root) / options_.udmabuf).string();
  std::error_code ec;
  if (!fs::is_directory(memory->sysfs, ec)) {
    throw DeviceError(memory->sysfs.string() + " does not exist: load the u-dma-buf module with a " + options_.udmabuf +
                      " node (see docs/drivers.md)");
  }
  memory->phys = ReadNumber(memory->sysfs / "phys_addr");
  memory->size = ReadNumber(memory->sysfs / "size");
  memory->fd = OpenOrThrow(memory->dev, O_RDWR, "u-dma-buf DMA memory");
  memory->map.Map(memory->fd.get(), memory->size, 0, memory->dev);
  memory->allocator = std::make_unique<RegionAllocator>(memory->phys, memory->size, memory->dev);
  memory_ = std::move(memory);
  return memory_;
}

std::unique_ptr<DmaBuffer> UioPlatform::Allocate(size_t bytes, size_t alignment) {
  auto memory = Memory();
  uint64_t offset;
  {
    std::lock_guard<std::mutex> lock(memory->mutex);
    offset = memory->allocator->Allocate(bytes, alignment);
  }
  return std::make_unique<UioBuffer>(std::move(memory), offset, bytes);
}

DmaRegion UioPlatform::dma_region() const {
  const auto memory = Memory();
  return DmaRegion{memory->phys, memory->size};
}

}  // namespace covis::drivers
