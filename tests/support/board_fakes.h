#pragma once
// What a board has that the twin has not, modelled around the twin's devices for the drivers' Board tests:
//  * WrappingPlatform: the twin, with a hook that may replace a device as a driver opens it;
//  * VitisExport: the Vitis HLS export of an IP — the hand RTL's register map without the words a Vitis
//    s_axilite slave does not have (they read 0, as its unmapped addresses do), under the device-tree node the
//    overlay gives it (compatible strings and covis,* one-cell properties);
//  * UioInterrupt: UIO's interrupt as uio_pdrv_genirq gives it — events counted per open file, a wait ending on an
//    event counted since the last read, the line masked after an event until EnableInterrupt; Left() puts it
//    where an earlier process that stopped mid-run (or a run that timed out) leaves it.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "sim/device/sim_platform.h"

namespace covis::test {

class WrappingPlatform : public sim::SimPlatform {
 public:
  using Wrap = std::function<std::unique_ptr<drivers::Device>(const std::string&, std::unique_ptr<drivers::Device>)>;
  WrappingPlatform(const sim::SimOptions& options, Wrap wrap) : SimPlatform(options), wrap_(std::move(wrap)) {}
  std::unique_ptr<drivers::Device> Open(const std::string& name) override { return wrap_(name, SimPlatform::Open(name)); }

 private:
  Wrap wrap_;
};

class VitisExport : public drivers::Device {
 public:
  VitisExport(std::unique_ptr<drivers::Device> inner, std::set<uint32_t> absent_registers,
              std::vector<std::string> compatible, std::map<std::string, uint32_t> properties)
      : inner_(std::move(inner)), absent_(std::move(absent_registers)), info_(inner_->info()) {
    info_.compatible = std::move(compatible);
    info_.properties = std::move(properties);
  }
  const drivers::DeviceInfo& info() const override { return info_; }
  uint32_t Read32(uint32_t offset) override { return absent_.count(offset) ? 0u : inner_->Read32(offset); }
  void Write32(uint32_t offset, uint32_t value) override { inner_->Write32(offset, value); }
  void EnableInterrupt() override { inner_->EnableInterrupt(); }
  void DiscardInterrupts() override { inner_->DiscardInterrupts(); }
  bool WaitInterrupt(std::chrono::microseconds timeout) override { return inner_->WaitInterrupt(timeout); }

 private:
  std::unique_ptr<drivers::Device> inner_;
  std::set<uint32_t> absent_;
  drivers::DeviceInfo info_;
};

// A WrappingPlatform hook that turns device `name` into its Vitis export.
inline WrappingPlatform::Wrap AsVitisExport(std::string name, std::set<uint32_t> absent_registers,
                                            std::vector<std::string> compatible,
                                            std::map<std::string, uint32_t> properties) {
  return [=](const std::string& opened, std::unique_ptr<drivers::Device> device) -> std::unique_ptr<drivers::Device> {
    if (opened != name) return device;
    return std::make_unique<VitisExport>(std::move(device), absent_registers, compatible, properties);
  };
}

class UioInterrupt : public drivers::Device {
 public:
  explicit UioInterrupt(std::unique_ptr<drivers::Device> inner) : inner_(std::move(inner)) {}
  void Left() { counted_ = masked_ = true; }
  const drivers::DeviceInfo& info() const override { return inner_->info(); }
  uint32_t Read32(uint32_t offset) override { return inner_->Read32(offset); }
  void Write32(uint32_t offset, uint32_t value) override { inner_->Write32(offset, value); }
  void EnableInterrupt() override {
    masked_ = false;
    inner_->EnableInterrupt();
  }
  void DiscardInterrupts() override {
    counted_ = false;
    inner_->DiscardInterrupts();
  }
  bool WaitInterrupt(std::chrono::microseconds timeout) override {
    if (counted_) {
      counted_ = false;
      return true;
    }
    if (masked_ || !inner_->WaitInterrupt(timeout)) return false;
    masked_ = true;
    return true;
  }

 private:
  std::unique_ptr<drivers::Device> inner_;
  bool counted_ = false, masked_ = false;
};

// A WrappingPlatform hook that gives each device in `names` UIO's interrupt, left pending, and collects them.
inline WrappingPlatform::Wrap WithLeftInterrupts(std::set<std::string> names, std::vector<UioInterrupt*>* lines) {
  return [=](const std::string& opened, std::unique_ptr<drivers::Device> device) -> std::unique_ptr<drivers::Device> {
    if (!names.count(opened)) return device;
    auto line = std::make_unique<UioInterrupt>(std::move(device));
    line->Left();
    lines->push_back(line.get());
    return line;
  };
}

}  // namespace covis::test
