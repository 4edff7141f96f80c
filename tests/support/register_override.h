#pragma once
// An IP that answers another ID or VERSION, for the driver tests that show a driver refuses an IP it does not know:
// RegisterOverridePlatform is a SimPlatform (the PL twin) whose device `device` reads `value` at register
// `offset`; every other access goes to the twin unchanged.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include "sim/device/sim_platform.h"

namespace covis::test {

class RegisterOverride : public drivers::Device {
 public:
  RegisterOverride(std::unique_ptr<drivers::Device> inner, uint32_t offset, uint32_t value)
      : inner_(std::move(inner)), offset_(offset), value_(value) {}
  const drivers::DeviceInfo& info() const override { return inner_->info(); }
  uint32_t Read32(uint32_t offset) override { return offset == offset_ ? value_ : inner_->Read32(offset); }
  void Write32(uint32_t offset, uint32_t value) override { inner_->Write32(offset, value); }
  void EnableInterrupt() override { inner_->EnableInterrupt(); }
  void DiscardInterrupts() override { inner_->DiscardInterrupts(); }
  bool WaitInterrupt(std::chrono::microseconds timeout) override { return inner_->WaitInterrupt(timeout); }

 private:
  std::unique_ptr<drivers::Device> inner_;
  uint32_t offset_, value_;
};

class RegisterOverridePlatform : public sim::SimPlatform {
 public:
  RegisterOverridePlatform(const sim::SimOptions& options, std::string device, uint32_t offset, uint32_t value)
      : SimPlatform(options), device_(std::move(device)), offset_(offset), value_(value) {}
  std::unique_ptr<drivers::Device> Open(const std::string& name) override {
    auto d = SimPlatform::Open(name);
    if (name == device_) return std::make_unique<RegisterOverride>(std::move(d), offset_, value_);
    return d;
  }

 private:
  std::string device_;
  uint32_t offset_, value_;
};

}  // namespace covis::test
