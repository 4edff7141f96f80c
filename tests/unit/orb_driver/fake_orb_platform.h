#pragma once
// A Platform with the two ORB IPs as C++ models instead of the twin, for driver tests that need no Verilator build:
// both devices have the register maps of hw/ip/orb/data/*.regs.json (ID, VERSION, ap_ctrl_hs, ISR toggle-on-write)
// under the overlay's device-tree nodes, UIO's interrupt (an event counted when the level line is high and not
// masked, the line masked after it until EnableInterrupt, DiscardInterrupts dropping counted events) and, once
// started, run a kernel — while the driver waits, as time passes only then — on a byte-addressed memory
// that is kept apart from the buffers' CPU copies (only SyncForDevice / SyncForCpu move data, as on the board), so
// a driver that forgets a sync or packs a record wrongly gets wrong results.
//
// The kernels are pluggable: ReferenceOrbKernels() reads and writes the contract's memory formats with the golden
// phase functions (sw/orb); hls/orb's C-sim tops plug in the same way.

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "drivers/device/device.h"
#include "drivers/device/region_allocator.h"

namespace covis::test {

// The memory the fake IPs see: bus addresses [base, base + bytes.size()).
struct FakeDdr {
  uint64_t base = 0x1000'0000;
  std::vector<uint8_t> bytes;
  // Throws DeviceError (an AXI error on the board) outside the memory.
  uint8_t* At(uint64_t address, size_t length);
};

// One IP run: the argument registers at start, the memory; returns the output registers (offset -> value).
using FakeKernel = std::function<std::map<uint32_t, uint32_t>(const std::map<uint32_t, uint32_t>& args, FakeDdr& ddr)>;

struct FakeOrbKernels {
  FakeKernel level, patch;
};
FakeOrbKernels ReferenceOrbKernels();

// Faults a test can inject per device.
struct FakeIpFaults {
  bool hang = false;                // start is accepted, done never comes
  uint32_t status_or = 0;           // ORed into STATUS after a run
  std::map<uint32_t, uint32_t> read_override;  // offset -> value (e.g. a wrong ID)
  uint64_t slverr_address = 0;      // a register access to this absolute address is a DeviceError (SLVERR)
};

class FakeOrbPlatform : public drivers::Platform {
 public:
  explicit FakeOrbPlatform(FakeOrbKernels kernels, size_t ddr_bytes = 32u << 20, bool with_patch = true);
  ~FakeOrbPlatform() override;

  std::string name() const override { return "fake"; }
  std::vector<drivers::DeviceInfo> List() const override;
  std::unique_ptr<drivers::Device> Open(const std::string& device_name) override;
  std::unique_ptr<drivers::DmaBuffer> Allocate(size_t bytes, size_t alignment) override;
  drivers::DmaRegion dma_region() const override;
  bool ResetFabric() override;

  FakeIpFaults& faults(const std::string& device_name);
  // The device-tree node of a device (compatible, covis,* properties), as Open will report it.
  drivers::DeviceInfo& node(const std::string& device_name);
  // Puts the device's interrupt where an earlier process that stopped mid-run leaves it: an event counted, the
  // line masked.
  void LeaveInterruptPending(const std::string& device_name);
  int runs(const std::string& device_name) const;
  size_t buffers_in_use() const;

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace covis::test
