#pragma once
// A fake Zynq user-space tree in a temporary folder: <root>/sys/class/uio/uioN/{name,maps/map0/...}, optionally
// the node's device tree under uioN/device/of_node, <root>/dev/uioN (a regular file standing in for the register
// map), <root>/irq/uioN (a FIFO standing in for the interrupt) + uioN.enable, and a u-dma-buf (<root>/dev/udmabuf0
// + its sysfs attributes).
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "drivers/device/uio_platform.h"

namespace covis::drivers::test {

namespace fs = std::filesystem;

inline void WriteFile(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

inline void SizedFile(const fs::path& p, size_t bytes) {
  fs::create_directories(p.parent_path());
  std::ofstream(p).close();
  fs::resize_file(p, bytes);
}

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

class FakeBoard {
 public:
  FakeBoard() {
    std::random_device rd;
    root_ = fs::temp_directory_path() / ("covis_fake_board_" + std::to_string(::getpid()) + "_" + std::to_string(rd()));
    fs::create_directories(root_ / "dev");
    fs::create_directories(root_ / "irq");
    fs::create_directories(root_ / "sys" / "class" / "uio");
  }
  ~FakeBoard() {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }

  // uioN named `name` with a register window of `size` bytes. As uio_pdrv_genirq reports it, `addr` is the page
  // the registers start in and `offset` their place inside that page (map0/offset).
  void AddUio(int n, const std::string& name, uint64_t addr, uint64_t size, uint64_t offset = 0) {
    const fs::path sys = root_ / "sys" / "class" / "uio" / ("uio" + std::to_string(n));
    WriteFile(sys / "name", name + "\n");
    char text[32];
    std::snprintf(text, sizeof(text), "0x%08llx\n", static_cast<unsigned long long>(addr));
    WriteFile(sys / "maps" / "map0" / "addr", text);
    std::snprintf(text, sizeof(text), "0x%08llx\n", static_cast<unsigned long long>(size));
    WriteFile(sys / "maps" / "map0" / "size", text);
    std::snprintf(text, sizeof(text), "0x%llx\n", static_cast<unsigned long long>(offset));
    WriteFile(sys / "maps" / "map0" / "offset", text);
    SizedFile(dev(n), std::max<uint64_t>(size, 4096));
    ::mkfifo(irq(n).c_str(), 0600);
    SizedFile(irq(n).string() + ".enable", 0);
  }

  // uioN's device-tree node as the kernel shows it (of_node: one file per property, in the flattened tree's
  // encoding): `compatible` as NUL-terminated strings, every cell big-endian, plus the properties every UIO node
  // has (name, reg) so that a reader must pick the vendor cells out.
  void AddDeviceTreeNode(int n, const std::vector<std::string>& compatible, const std::map<std::string, uint32_t>& cells) {
    const fs::path node = root_ / "sys" / "class" / "uio" / ("uio" + std::to_string(n)) / "device" / "of_node";
    fs::create_directories(node);
    std::string strings;
    for (const auto& c : compatible) strings += c + std::string(1, '\0');
    WriteBinary(node / "compatible", strings);
    WriteBinary(node / "name", std::string("slot") + std::string(1, '\0'));
    WriteBinary(node / "reg", BigEndian({0x4000'0000u, 0x1'0000u}));
    for (const auto& [name, value] : cells) WriteBinary(node / name, BigEndian({value}));
  }

  void AddUdmabuf(uint64_t phys, uint64_t size) {
    const fs::path sys = udmabuf_sys();
    WriteFile(sys / "phys_addr", "0x" + Hex(phys) + "\n");
    WriteFile(sys / "size", std::to_string(size) + "\n");
    for (const char* f : {"sync_offset", "sync_size", "sync_direction", "sync_for_cpu", "sync_for_device"}) {
      WriteFile(sys / f, "");
    }
    SizedFile(root_ / "dev" / "udmabuf0", size);
  }

  // <root>/dev/mem as a sparse regular file covering physical addresses [0, end): what the /dev/mem fallback maps.
  void AddDevMem(uint64_t end) { SizedFile(root_ / "dev" / "mem", end); }
  fs::path devmem() const { return root_ / "dev" / "mem"; }

  UioOptions options() const {
    UioOptions o;
    o.sysfs_root = (root_ / "sys").string();
    o.dev_root = (root_ / "dev").string();
    o.fake_irq_dir = (root_ / "irq").string();
    return o;
  }

  fs::path root() const { return root_; }
  fs::path dev(int n) const { return root_ / "dev" / ("uio" + std::to_string(n)); }
  fs::path irq(int n) const { return root_ / "irq" / ("uio" + std::to_string(n)); }
  fs::path udmabuf_sys() const { return root_ / "sys" / "class" / "u-dma-buf" / "udmabuf0"; }

 private:
  static void WriteBinary(const fs::path& p, const std::string& bytes) {
    std::ofstream(p, std::ios::binary).write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  static std::string BigEndian(const std::vector<uint32_t>& cells) {
    std::string bytes;
    for (uint32_t c : cells) {
      for (int shift = 24; shift >= 0; shift -= 8) bytes.push_back(static_cast<char>((c >> shift) & 0xFF));
    }
    return bytes;
  }
  static std::string Hex(uint64_t v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%llx", static_cast<unsigned long long>(v));
    return text;
  }
  fs::path root_;
};

}  // namespace covis::drivers::test
