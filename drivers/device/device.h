#pragma once
// The device layer: what an accelerator driver may touch. One accelerator's AXI4-Lite register window, DMA-able
// memory, its interrupt line, and a fabric reset. Backends: the Zynq board through UIO + u-dma-buf
// (uio_platform.h), the Verilator twin of the programmable logic (sim_platform.h), or none.
//
// A driver is written only against these classes, so the same code runs on the board and in the twin.
// Every failure of the hardware (timeout, bus error, missing file) is a covis::DeviceError whose message names
// the register address or the file.

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace covis::drivers {

// A contiguous, physically addressed piece of memory the PL can reach through DMA. The CPU works on data(); the
// fabric sees bus_address(). Caches are not coherent on the HP ports: call SyncForDevice() after the CPU wrote
// and before the PL reads, SyncForCpu() after the PL wrote and before the CPU reads. (The twin enforces this: it
// keeps the CPU view and the DDR model apart and copies only at the sync calls.)
class DmaBuffer {
 public:
  virtual ~DmaBuffer() = default;
  virtual uint8_t* data() = 0;
  virtual uint64_t bus_address() const = 0;
  virtual size_t size() const = 0;
  virtual void SyncForDevice() = 0;
  virtual void SyncForCpu() = 0;
};

// Where DMA may go: [bus_base, bus_base + size). A driver checks a transfer against it before touching hardware.
struct DmaRegion {
  uint64_t bus_base = 0;
  uint64_t size = 0;
  bool Contains(uint64_t address, uint64_t bytes) const {
    return address >= bus_base && bytes <= size && address - bus_base <= size - bytes;
  }
};

// One accelerator (or one DMA engine) as the platform lists it.
struct DeviceInfo {
  DeviceInfo() = default;
  // Name, window and location, as a platform without device-tree knowledge (a test double) gives them.
  DeviceInfo(std::string name_, uint64_t base_address_, uint64_t window_size_, std::string location_,
             std::vector<std::string> compatible_ = {}, std::map<std::string, uint32_t> properties_ = {})
      : name(std::move(name_)),
        base_address(base_address_),
        window_size(window_size_),
        location(std::move(location_)),
        compatible(std::move(compatible_)),
        properties(std::move(properties_)) {}

  std::string name;           // e.g. "fast_accel", "fast_dma" (the UIO name on the board)
  uint64_t base_address = 0;  // bus address of the register window (M_AXI_GP0: 0x4000_0000 + n * 0x1_0000)
  uint64_t window_size = 0;   // bytes
  std::string location;       // "/sys/class/uio/uio3" on the board, "twin slot 0" in the twin
  // The device-tree node's compatible strings, most specific first ("covis,fast-accel-1", "generic-uio"): on the
  // board what the overlay says (the kernel shows it under /sys/class/uio/uioN/device/of_node), in the twin what
  // the overlay gives that slot. Empty when the platform cannot tell. It identifies an IP whose register map has
  // no ID register (a Vitis export), see ip_identity.h.
  std::vector<std::string> compatible;
  // The node's vendor properties of one 32-bit cell ("covis,max-width" -> 2048): the build parameters of an IP
  // whose register map does not report them.
  std::map<std::string, uint32_t> properties;
};

// One accelerator's register window and interrupt line.
class Device {
 public:
  virtual ~Device() = default;
  virtual const DeviceInfo& info() const = 0;

  // 32-bit access at a byte offset into the window (offset must be 4-aligned and inside the window; otherwise
  // InputError). A bus error response is a DeviceError naming the absolute address.
  virtual uint32_t Read32(uint32_t offset) = 0;
  virtual void Write32(uint32_t offset, uint32_t value) = 0;

  // Unmasks this device's interrupt line at the platform (UIO: write 1 to /dev/uioN). Call it after the IP's own
  // interrupt status has been acknowledged, before starting the next operation.
  virtual void EnableInterrupt() = 0;

  // Drops the interrupt events that came before now, so that the next WaitInterrupt waits for a new one (UIO
  // counts events per open file: one from before a reset, or from a run that timed out, would end the next wait
  // at once). Call it after the IP's own interrupt status was cleared and before EnableInterrupt. The twin's line
  // is a level that the IP's status drives, so it has no events to drop.
  virtual void DiscardInterrupts() {}

  // Blocks until the interrupt line fires or `timeout` passes (board: wall time; twin: fabric time at the twin's
  // clock). Returns false on timeout; never blocks forever.
  virtual bool WaitInterrupt(std::chrono::microseconds timeout) = 0;
};

// Counters of the twin: cycles it ran and the wall time spent running them.
struct FabricCounters {
  uint64_t cycles = 0;
  double clock_hz = 0.0;
  double wall_seconds = 0.0;
  double FabricSeconds() const { return clock_hz > 0 ? static_cast<double>(cycles) / clock_hz : 0.0; }
  double CyclesPerSecond() const { return wall_seconds > 0 ? static_cast<double>(cycles) / wall_seconds : 0.0; }
};

// A board or the twin: the accelerators it has, DMA memory, reset.
class Platform {
 public:
  virtual ~Platform() = default;
  virtual std::string name() const = 0;  // "board", "sim"
  virtual std::vector<DeviceInfo> List() const = 0;
  // Opens a device by name; DeviceError naming what was looked for and where when it is absent.
  virtual std::unique_ptr<Device> Open(const std::string& device_name) = 0;
  // A buffer of at least `bytes` bytes, aligned to `alignment` (a power of two) on the bus.
  virtual std::unique_ptr<DmaBuffer> Allocate(size_t bytes, size_t alignment = 64) = 0;
  virtual DmaRegion dma_region() const = 0;
  // Pulses the PL reset line (twin: ap_rst_n of every IP; board: the GPIO reset line when one is configured).
  // Returns false when the platform has no reset line; the driver then uses the IPs' soft resets.
  virtual bool ResetFabric() = 0;
  // The twin's cycle counters; nullopt on the board.
  virtual std::optional<FabricCounters> Counters() const { return std::nullopt; }
};

}  // namespace covis::drivers
