#include "drivers/device/uio_platform.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <utility>

#include "drivers/device/region_allocator.h"
#include "drivers/device/errors.h"

namespace covis::drivers {

namespace fs = std::filesystem;

namespace {

std::string Hex(uint64_t v) {
  char text[32];
  std::snprintf(text, sizeof(text), "0x%08llx", static_cast<unsigned long long>(v));
  return text;
}

std::string Errno(const std::string& what, const std::string& path) {
  return what + " " + path + ": " + std::strerror(errno);
}

std::string ReadLine(const fs::path& path) {
  std::ifstream in(path);
  if (!in) throw DeviceError("cannot read " + path.string() + ": " + std::strerror(errno));
  std::string line;
  std::getline(in, line);
  return line;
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
    nodes.push_back(std::move(node));
  }
  std::sort(nodes.begin(), nodes.end(), [](const UioNode& a, const UioNode& b) { return a.info.base_address < b.info.base_address; });
  return nodes;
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
  }

  const DeviceInfo& info() const override { return node_.info; }

  uint32_t Read32(uint32_t offset) override {
    Check(offset);
    return *reinterpret_cast<volatile const uint32_t*>(regs_ + offset);
  }

  void Write32(uint32_t offset, uint32_t value) override {
    Check(offset);
    *reinterpret_cast<volatile uint32_t*>(regs_ + offset) = value;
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
    const int fd = irq_fd_.get() >= 0 ? irq_fd_.get() : dev_fd_.get();
    pollfd p{fd, POLLIN, 0};
    const int ms = timeout.count() <= 0 ? 0 : static_cast<int>(std::max<int64_t>(1, (timeout.count() + 999) / 1000));
    int r;
    do {
      r = ::poll(&p, 1, ms);
    } while (r < 0 && errno == EINTR);
    if (r < 0) throw DeviceError(Errno("poll failed on", irq_path_));
    if (r == 0) return false;
    uint32_t count = 0;
    const ssize_t n = ::read(fd, &count, sizeof(count));
    if (n != sizeof(count)) {
      throw DeviceError(Errno("short read of the interrupt count from", irq_path_));
    }
    return true;
  }

 private:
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

struct UioPlatform::DmaMemory {
  fs::path sysfs;
  std::string dev;
  Fd fd;
  Mapping map;
  uint64_t phys = 0;
  uint64_t size = 0;
  std::unique_ptr<RegionAllocator> allocator;
};

namespace {

class UioBuffer final : public DmaBuffer {
 public:
  UioBuffer(std::shared_ptr<UioPlatform::DmaMemory> memory, uint64_t offset, size_t bytes)
      : memory_(std::move(memory)), offset_(offset), bytes_(bytes) {}
  ~UioBuffer() override { memory_->allocator->Free(offset_); }
  uint8_t* data() override { return static_cast<uint8_t*>(memory_->map.base) + offset_; }
  uint64_t bus_address() const override { return memory_->phys + offset_; }
  size_t size() const override { return bytes_; }
  void SyncForDevice() override { Sync(1, "sync_for_device"); }
  void SyncForCpu() override { Sync(2, "sync_for_cpu"); }

 private:
  // u-dma-buf: the range and direction first, then the trigger (1 = DMA_TO_DEVICE, 2 = DMA_FROM_DEVICE).
  void Sync(int direction, const char* trigger) {
    WriteText(memory_->sysfs / "sync_offset", std::to_string(offset_));
    WriteText(memory_->sysfs / "sync_size", std::to_string(bytes_));
    WriteText(memory_->sysfs / "sync_direction", std::to_string(direction));
    WriteText(memory_->sysfs / trigger, "1");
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

void UioPlatform::MapDmaMemory() const {
  if (memory_) return;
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
}

std::unique_ptr<DmaBuffer> UioPlatform::Allocate(size_t bytes, size_t alignment) {
  MapDmaMemory();
  const uint64_t offset = memory_->allocator->Allocate(bytes, alignment);
  return std::make_unique<UioBuffer>(memory_, offset, bytes);
}

DmaRegion UioPlatform::dma_region() const {
  MapDmaMemory();
  return DmaRegion{memory_->phys, memory_->size};
}

}  // namespace covis::drivers
