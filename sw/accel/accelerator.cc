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
  if (auto it = uses_.find(site.kernel); it != uses_.end() && it->second.gave_up) {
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

int Accelerator::RecordFault(const std::string& kernel, const std::string& what, bool cleared) {
  std::lock_guard<std::mutex> lock(mutex_);
  KernelUse& use = uses_[kernel];
  use.kernel = kernel;
  ++use.faults;
  use.last_fault = what;
  if (!cleared || use.faults >= options_.max_faults) use.gave_up = true;
  return use.faults;
}

int Accelerator::FaultCount(const std::string& kernel) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = uses_.find(kernel);
  return it == uses_.end() ? 0 : it->second.faults;
}

bool Accelerator::GaveUp(const std::string& kernel) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = uses_.find(kernel);
  return it != uses_.end() && it->second.gave_up;
}

bool Accelerator::FallsBack() const {
  if (given_) return options_.on_fault != OnFault::kFail;
  return options_.FallsBack();
}

void Accelerator::RecordCall(const std::string& kernel, const std::string& backend,
                             const std::string& software_reason) {
  std::lock_guard<std::mutex> lock(mutex_);
  KernelUse& use = uses_[kernel];
  use.kernel = kernel;
  if (backend == "software") {
    ++use.software_calls;
    use.software_reason = software_reason;
  } else {
    ++use.fabric_calls;
    use.fabric = backend;
  }
}

std::vector<KernelUse> Accelerator::Uses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<KernelUse> uses;
  for (const auto& [kernel, use] : uses_) uses.push_back(use);
  return uses;
}

namespace {

std::string Calls(int n) { return std::to_string(n) + (n == 1 ? " call" : " calls"); }

}  // namespace

std::string FrontEndRan(const Accelerator& accelerator) {
  std::string orb = "sw", matcher = "bf";
  for (const KernelUse& use : accelerator.Uses()) {
    if (use.Ran().empty()) continue;
    if (use.kernel == "ORB") orb = use.Ran();
    if (use.kernel == "matcher") matcher = use.Ran();
  }
  return "covis::Orb(" + orb + ") + covis::Matcher(" + matcher + ")";
}

std::string KernelUse::Ran() const {
  if (fabric_calls == 0) return software_calls == 0 ? "" : "software";
  return software_calls == 0 ? fabric : fabric + "+software";
}

std::string KernelUse::Describe() const {
  std::string text = kernel + ": ";
  if (fabric_calls == 0 && software_calls == 0) return text + "not called";
  if (software_calls == 0) {
    text += fabric + ", " + Calls(fabric_calls);
  } else if (fabric_calls == 0) {
    text += "software, " + Calls(software_calls) + " (" + software_reason + ")";
  } else {
    text += fabric + " for " + Calls(fabric_calls) + ", software for " + Calls(software_calls);
  }
  if (faults > 0) {
    text += "; fell back after " + std::to_string(faults) + (faults == 1 ? " fault" : " faults") +
            (gave_up ? ", then software for good" : "") + " (last: " + last_fault + ")";
  }
  return text;
}

std::string Accelerator::ResetAfterFault(drivers::Platform* platform, const std::function<void()>& soft_reset,
                                         const std::string& soft_reset_name, bool* cleared) {
  if (cleared) *cleared = true;
  if (options_.reset_line && options_.reset_line()) return "PL reset through the reset line";
  if (platform && platform->ResetFabric()) return "PL reset (" + platform->name() + ")";
  if (cleared) *cleared = false;
  if (!soft_reset) return "no reset";
  try {
    soft_reset();
    return soft_reset_name;
  } catch (const DeviceError& e) {
    return soft_reset_name + " failed too: " + e.what();
  }
}

}  // namespace covis::accel
