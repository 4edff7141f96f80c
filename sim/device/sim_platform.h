#pragma once
// The twin backend: the device interface over the Verilated PL (sim/pl). Register accesses are AXI4-Lite
// transactions on GP0, buffers live in the DDR model's address space (with a separate CPU copy: only
// SyncForDevice / SyncForCpu move data, as the caches on the board do), an interrupt wait runs the fabric clock
// until the line rises or the timeout, converted to cycles at the twin's clock, has passed.

#include <memory>

#include "drivers/device/device.h"
#include "sim/pl/pl_twin.h"
#include "sim/pl/twin_options.h"

namespace covis::sim {

class SimPlatform : public drivers::Platform {
 public:
  explicit SimPlatform(const SimOptions& options);
  ~SimPlatform() override;

  std::string name() const override { return "sim"; }
  std::vector<drivers::DeviceInfo> List() const override;
  std::unique_ptr<drivers::Device> Open(const std::string& device_name) override;
  std::unique_ptr<drivers::DmaBuffer> Allocate(size_t bytes, size_t alignment) override;
  drivers::DmaRegion dma_region() const override;
  bool ResetFabric() override;
  std::optional<drivers::FabricCounters> Counters() const override;

  // Tests reach through to inject faults.
  PlTwin& twin();

  struct State;

 private:
  std::shared_ptr<State> state_;
};

}  // namespace covis::sim
