#include "sim/device/sim_platform.h"

#include <cstdio>
#include <cstring>
#include <vector>

#include "drivers/device/region_allocator.h"
#include "drivers/device/errors.h"
#include "drivers/device/hex.h"

namespace covis::sim {

using drivers::DeviceInfo;
using drivers::Device;
using drivers::DmaBuffer;
using drivers::DmaRegion;
using drivers::FabricCounters;
using drivers::RegionAllocator;


// Shared by the platform, its devices and its buffers, so that a buffer or device outliving the platform object
// stays valid.
struct SimPlatform::State {
  SimOptions options;
  std::unique_ptr<PlTwin> twin;
  RegionAllocator allocator;
  std::vector<bool> irq_enabled;

  explicit State(const SimOptions& o)
      : options(o),
        twin(CreatePlTwin(o.twin)),
        allocator(o.twin.ddr.base_address, o.twin.ddr.size_bytes, "of the twin's DDR model"),
        irq_enabled(32, true) {}
};

namespace {

class SimBuffer final : public DmaBuffer {
 public:
  SimBuffer(std::shared_ptr<SimPlatform::State> state, uint64_t offset, size_t bytes)
      : state_(std::move(state)), offset_(offset), cpu_(bytes, 0) {}
  ~SimBuffer() override { state_->allocator.Free(offset_); }
  uint8_t* data() override { return cpu_.data(); }
  uint64_t bus_address() const override { return state_->allocator.base() + offset_; }
  size_t size() const override { return cpu_.size(); }
  void SyncForDevice() override { state_->twin->ddr().Write(bus_address(), cpu_.data(), cpu_.size()); }
  void SyncForCpu() override { state_->twin->ddr().Read(bus_address(), cpu_.data(), cpu_.size()); }

 private:
  std::shared_ptr<SimPlatform::State> state_;
  uint64_t offset_;
  std::vector<uint8_t> cpu_;  // the CPU's view; the DDR model holds the device's
};

class SimDevice final : public Device {
 public:
  SimDevice(std::shared_ptr<SimPlatform::State> state, DeviceInfo info, int irq)
      : state_(std::move(state)), info_(std::move(info)), irq_(irq) {}

  const DeviceInfo& info() const override { return info_; }

  uint32_t Read32(uint32_t offset) override {
    const uint64_t address = CheckOffset(offset);
    uint32_t value = 0;
    const AxiResp resp =
        state_->twin->Read32(static_cast<uint32_t>(address), &value, state_->options.axi_timeout_cycles);
    if (resp != AxiResp::kOkay) Fail("reading", address, resp);
    return value;
  }

  void Write32(uint32_t offset, uint32_t value) override {
    const uint64_t address = CheckOffset(offset);
    const AxiResp resp =
        state_->twin->Write32(static_cast<uint32_t>(address), value, state_->options.axi_timeout_cycles);
    if (resp != AxiResp::kOkay) Fail("writing " + Hex(value) + " to", address, resp);
  }

  void EnableInterrupt() override {
    if (irq_ >= 0) state_->irq_enabled[irq_] = true;
  }

  // Like a UIO line: it fires once, then stays masked until EnableInterrupt().
  bool WaitInterrupt(std::chrono::microseconds timeout) override {
    if (irq_ < 0 || !state_->irq_enabled[irq_]) {
      state_->twin->Run(TimeoutCycles(timeout));
      return false;
    }
    if (!state_->twin->RunUntilIrq(1u << irq_, TimeoutCycles(timeout))) return false;
    state_->irq_enabled[irq_] = false;
    return true;
  }

 private:
  uint64_t TimeoutCycles(std::chrono::microseconds timeout) const {
    const double cycles = static_cast<double>(timeout.count()) * 1e-6 * state_->options.twin.clock_hz;
    return cycles < 1 ? 1 : static_cast<uint64_t>(cycles);
  }

  uint64_t CheckOffset(uint32_t offset) const {
    if (offset % 4 != 0 || offset >= info_.window_size) {
      throw InputError("register offset " + Hex(offset) + " of " + info_.name + " is not a 4-aligned offset inside its " +
                       Hex(info_.window_size) + "-byte window");
    }
    return info_.base_address + offset;
  }

  [[noreturn]] void Fail(const std::string& what, uint64_t address, AxiResp resp) const {
    throw DeviceError("twin: AXI " + std::string(AxiRespName(resp)) + " " + what + " " + Hex(address) + " (" +
                      info_.name + " + " + Hex(address - info_.base_address) + ")");
  }

  std::shared_ptr<SimPlatform::State> state_;
  DeviceInfo info_;
  int irq_;
};

}  // namespace

SimPlatform::SimPlatform(const SimOptions& options) {
  options.Check();
  state_ = std::make_shared<State>(options);
}

SimPlatform::~SimPlatform() = default;

PlTwin& SimPlatform::twin() { return *state_->twin; }

namespace {

DeviceInfo SlotInfo(const TwinSlot& slot, const std::string& top) {
  DeviceInfo info;
  info.name = slot.name;
  info.base_address = slot.base;
  info.window_size = slot.size;
  info.location = "twin (" + top + " top) slot " + std::to_string((slot.base - 0x4000'0000u) >> 16);
  info.compatible = slot.compatible;
  return info;
}

}  // namespace

std::vector<DeviceInfo> SimPlatform::List() const {
  std::vector<DeviceInfo> list;
  for (const auto& slot : state_->twin->slots()) list.push_back(SlotInfo(slot, state_->options.twin.top));
  return list;
}

std::unique_ptr<Device> SimPlatform::Open(const std::string& device_name) {
  for (const auto& slot : state_->twin->slots()) {
    if (slot.name == device_name) {
      return std::make_unique<SimDevice>(state_, SlotInfo(slot, state_->options.twin.top), slot.irq);
    }
  }
  std::string names;
  for (const auto& slot : state_->twin->slots()) names += (names.empty() ? "" : ", ") + slot.name;
  throw DeviceError("twin (" + state_->options.twin.top + " top) has no device '" + device_name + "' (it has: " + names + ")");
}

std::unique_ptr<DmaBuffer> SimPlatform::Allocate(size_t bytes, size_t alignment) {
  const uint64_t offset = state_->allocator.Allocate(bytes, alignment);
  return std::make_unique<SimBuffer>(state_, offset, bytes);
}

DmaRegion SimPlatform::dma_region() const {
  return DmaRegion{state_->options.twin.ddr.base_address, state_->options.twin.ddr.size_bytes};
}

bool SimPlatform::ResetFabric() {
  state_->twin->Reset();
  for (size_t i = 0; i < state_->irq_enabled.size(); ++i) state_->irq_enabled[i] = true;
  return true;
}

std::optional<FabricCounters> SimPlatform::Counters() const {
  return FabricCounters{state_->twin->cycles(), state_->options.twin.clock_hz, state_->twin->wall_seconds()};
}

}  // namespace covis::sim
