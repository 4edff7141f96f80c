#include "sw/accel/accelerator.h"

#include "sw/core/error.h"

#if COVIS_WITH_TWIN
#include "sim/device/sim_platform.h"
#endif

namespace covis::accel {
namespace {

std::unique_ptr<drivers::Platform> OpenTwin(const AccelOptions& options, const std::string& top) {
#if COVIS_WITH_TWIN
  sim::SimOptions sim = options.sim;
  sim.twin.top = top;
  return std::make_unique<sim::SimPlatform>(sim);
#else
  (void)options;
  throw InputError("--accel sim: this covis was built without the Verilator twin of PL top '" + top +
                   "' (COVIS_WITH_TWIN=OFF)");
#endif
}

std::string NoDevice(const AccelOptions& options, const std::string& device) {
  return "no UIO device '" + device + "' under " + options.board.sysfs_root + "/class/uio";
}

std::string NoBoardDevice(const AccelOptions& options, const std::string& device) {
  return "--accel board: no UIO device named '" + device + "' under " + options.board.sysfs_root + "/class/uio";
}

std::string ResolvedTwinTop(const AccelOptions& options, const std::string& kernel_top) {
  return options.sim.twin.top == sim::PlTwinOptions{}.top ? kernel_top : options.sim.twin.top;
}

}  // namespace

std::unique_ptr<drivers::Platform> OpenPlatform(const AccelOptions& options, const std::string& device,
                                                const std::string& twin_top, std::string* why) {
  options.Check();
  switch (options.backend) {
    case Backend::kOff:
      *why = "--accel off";
      return nullptr;
    case Backend::kSim:
      *why = "twin of the PL";
      return OpenTwin(options, ResolvedTwinTop(options, twin_top));
    case Backend::kBoard:
      if (!drivers::UioDevicePresent(options.board, device)) {
        throw DeviceError(NoBoardDevice(options, device));
      }
      *why = "board";
      return std::make_unique<drivers::UioPlatform>(options.board);
    case Backend::kAuto:
      if (drivers::UioDevicePresent(options.board, device)) {
        *why = "board (found " + device + ")";
        return std::make_unique<drivers::UioPlatform>(options.board);
      }
      *why = NoDevice(options, device);
      return nullptr;
  }
  return nullptr;
}

std::shared_ptr<Accelerator> Accelerator::Create(const AccelOptions& options) {
  options.Check();
  return std::shared_ptr<Accelerator>(new Accelerator(options));
}

std::shared_ptr<Accelerator> Accelerator::OnPlatform(std::unique_ptr<drivers::Platform> platform,
                                                     const AccelOptions& options) {
  if (!platform) throw InputError("accelerator: no platform given");
  AccelOptions checked = options;
  checked.backend = Backend::kOff;  // the platform is given: nothing of the board's or the twin's is opened
  checked.Check();
  std::shared_ptr<Accelerator> accelerator(new Accelerator(options));
  accelerator->given_ = std::move(platform);
  return accelerator;
}

Accelerator::Accelerator(const AccelOptions& options) : options_(options) {}

Accelerator::~Accelerator() = default;

std::string Accelerator::TwinTop(const KernelSite& site) const { return ResolvedTwinTop(options_, site.twin_top); }

drivers::Platform* Accelerator::PlatformFor(const KernelSite& site, std::string* why) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (faults_.count(site.kernel) && faults_.at(site.kernel) > 0) {
    *why = "accelerator failed";
    return nullptr;
  }
  if (given_) {
    *why = given_->name();
    return given_.get();
  }
  switch (options_.backend) {
    case Backend::kOff:
      *why = "--accel off";
      return nullptr;
    case Backend::kSim: {
      const std::string top = TwinTop(site);
      auto& twin = twins_[top];
      if (!twin) twin = OpenTwin(options_, top);
      *why = "twin of the PL";
      return twin.get();
    }
    case Backend::kBoard:
    case Backend::kAuto: {
      if (!drivers::UioDevicePresent(options_.board, site.device)) {
        if (options_.backend == Backend::kBoard) throw DeviceError(NoBoardDevice(options_, site.device));
        *why = NoDevice(options_, site.device);
        return nullptr;
      }
      if (!board_) board_ = std::make_unique<drivers::UioPlatform>(options_.board);
      *why = options_.backend == Backend::kBoard ? "board" : "board (found " + site.device + ")";
      return board_.get();
    }
  }
  return nullptr;
}

drivers::Platform* Accelerator::OpenedPlatform(const KernelSite& site) const {
  std::lock_guard<std::mutex> lock(mutex_);
  if (given_) return given_.get();
  if (options_.backend == Backend::kSim) {
    auto it = twins_.find(TwinTop(site));
    return it == twins_.end() ? nullptr : it->second.get();
  }
  return board_.get();
}

void Accelerator::MarkFaulted(const std::string& kernel) {
  std::lock_guard<std::mutex> lock(mutex_);
  ++faults_[kernel];
}

bool Accelerator::Faulted(const std::string& kernel) const { return FaultCount(kernel) > 0; }

int Accelerator::FaultCount(const std::string& kernel) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = faults_.find(kernel);
  return it == faults_.end() ? 0 : it->second;
}

std::string Accelerator::ResetAfterFault(drivers::Platform* platform, const std::function<void()>& soft_reset,
                                         const std::string& soft_reset_name) {
  if (options_.reset_line && options_.reset_line()) return "PL reset through the reset line";
  if (platform && platform->ResetFabric()) return "PL reset (" + platform->name() + ")";
  if (!soft_reset) return "no reset";
  try {
    soft_reset();
    return soft_reset_name;
  } catch (const DeviceError& e) {
    return soft_reset_name + " failed too: " + e.what();
  }
}

}  // namespace covis::accel
