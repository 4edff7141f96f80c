#pragma once
// The board backend: accelerators exported by the kernel's generic-uio driver, DMA memory from u-dma-buf.
//  * each accelerator (and each DMA engine) is a device-tree node with compatible = "generic-uio"; its UIO name is
//    the node name ("fast_accel", "fast_dma"), found under <sysfs_root>/class/uio/uioN/name;
//  * registers: map 0 of that node, <sysfs_root>/class/uio/uioN/maps/map0/{addr,size,offset}, mmapped from
//    <dev_root>/uioN at offset 0 (map M sits at M * page size);
//  * interrupts: poll() + read() of 4 bytes on <dev_root>/uioN with a timeout; writing 1 re-enables the line (after
//    the driver acknowledged the IP's own interrupt status);
//  * identity: the node's compatible strings and one-cell vendor properties from
//    <sysfs_root>/class/uio/uioN/device/of_node (DeviceInfo::compatible, DeviceInfo::properties);
//  * register accesses that the bus answers with an error (SIGBUS) are DeviceErrors naming the address;
//  * DMA memory: <dev_root>/<udmabuf> mmapped whole, its bus address and size from
//    <sysfs_root>/class/u-dma-buf/<udmabuf>/{phys_addr,size}, cache maintenance with one packed command written
//    to sync_for_device / sync_for_cpu. Allocation and syncs are thread-safe (one lock per platform's memory).
// The roots are options so that the tests run against a fake tree of regular files in a temporary folder.

#include <memory>
#include <mutex>
#include <string>

#include "drivers/device/device.h"

namespace covis::drivers {

struct UioOptions {
  std::string sysfs_root = "/sys";
  std::string dev_root = "/dev";
  std::string udmabuf = "udmabuf0";
  // Map registers through <dev_root>/mem at the physical address sysfs reports (map0/addr + map0/offset) instead
  // of mmapping /dev/uioN (for kernels where the UIO mapping is unavailable; needs root and a kernel without
  // STRICT_DEVMEM on that range).
  bool use_devmem = false;
  // Test hook: read interrupts from <fake_irq_dir>/uioN (a FIFO) and write re-enables to
  // <fake_irq_dir>/uioN.enable (a regular file), because a regular file stands in for /dev/uioN's mapping but
  // cannot block. Empty on a board.
  std::string fake_irq_dir;

  void Check() const;  // InputError naming the field
};

// True when <sysfs_root>/class/uio lists a device named `name` (what --accel auto looks for).
bool UioDevicePresent(const UioOptions& options, const std::string& name);

class UioPlatform : public Platform {
 public:
  explicit UioPlatform(const UioOptions& options);
  ~UioPlatform() override;

  std::string name() const override { return "board"; }
  std::vector<DeviceInfo> List() const override;
  std::unique_ptr<Device> Open(const std::string& device_name) override;
  // The first call maps the u-dma-buf; DeviceError naming the file when it is missing. Safe from several threads.
  std::unique_ptr<DmaBuffer> Allocate(size_t bytes, size_t alignment) override;
  DmaRegion dma_region() const override;
  bool ResetFabric() override { return false; }

  struct DmaMemory;

 private:
  // The u-dma-buf, mapped on first use.
  std::shared_ptr<DmaMemory> Memory() const;
  UioOptions options_;
  mutable std::mutex memory_mutex_;
  mutable std::shared_ptr<DmaMemory> memory_;
};

}  // namespace covis::drivers
