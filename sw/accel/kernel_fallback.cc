#include "sw/accel/kernel_fallback.h"

#include <iostream>
#include <utility>

namespace covis::accel {

KernelFallback::KernelFallback(std::shared_ptr<Accelerator> accelerator, KernelSite site)
    : accelerator_(std::move(accelerator)), site_(std::move(site)) {
  if (!accelerator_) software_reason_ = "--accel off";
}

void KernelFallback::set_soft_reset(std::function<void()> soft_reset, std::string name) {
  soft_reset_ = std::move(soft_reset);
  soft_reset_name_ = std::move(name);
}

drivers::Platform* KernelFallback::Platform() {
  if (!accelerator_) return nullptr;
  try {
    drivers::Platform* platform = accelerator_->PlatformFor(site_, &software_reason_);
    if (platform) software_reason_.clear();
    return platform;
  } catch (const DeviceError& e) {
    if (!accelerator_->FallsBack()) throw;
    Fail(nullptr, e.what());
    return nullptr;
  }
}

void KernelFallback::Record() {
  if (accelerator_) accelerator_->RecordCall(site_.kernel, last_backend_, software_reason_);
}

uint64_t KernelFallback::FabricCycles(const drivers::Platform& platform) {
  const auto counters = platform.Counters();
  return counters ? counters->cycles : 0;
}

double KernelFallback::clock_hz() const {
  if (last_backend_ != "sim" || !accelerator_) return 0.0;
  return accelerator_->options().sim.twin.clock_hz;
}

AccelRunStats KernelFallback::LastRun() const {
  AccelRunStats stats;
  stats.backend = last_backend_;
  stats.fabric_cycles = last_cycles_;
  stats.clock_hz = clock_hz();
  return stats;
}

void KernelFallback::Log(const std::string& line) const {
  const bool log = accelerator_ ? accelerator_->options().log : true;
  if (log) std::cerr << "covis: " << line << "\n";
}

void KernelFallback::Fail(drivers::Platform* platform, const std::string& what) {
  bool cleared = false;
  const std::string reset = accelerator_->ResetAfterFault(platform, soft_reset_, soft_reset_name_, &cleared);
  const int faults = accelerator_->RecordFault(site_.kernel, what, cleared && platform != nullptr);
  last_reason_ = what;
  if (!accelerator_->FallsBack()) {
    throw DeviceError(site_.kernel + " accelerator failed: " + what + "; " + reset + "; --accel " +
                      BackendName(accelerator_->options().backend) +
                      " does not fall back to software (--accel auto or --on-fault fallback does)");
  }
  if (accelerator_->GaveUp(site_.kernel)) {
    Log("warning: " + site_.kernel + " accelerator failed: " + what + "; " + reset + "; " + site_.subject +
        " runs in software from now on");
    software_reason_ = "accelerator failed";
  } else {
    Log("warning: " + site_.kernel + " accelerator failed: " + what + "; " + reset + "; this call runs in " +
        "software, the next one on the fabric again (fault " + std::to_string(faults) + " of at most " +
        std::to_string(accelerator_->options().max_faults) + ")");
    software_reason_ = "after a fault";
  }
  announced_ = true;  // the warning said which runs
}

void KernelFallback::Announce(const drivers::Platform& platform) {
  if (announced_) return;
  announced_ = true;
  const double hz = clock_hz();
  if (hz > 0) {
    Log(site_.kernel + " ran on the " + platform.name() + " accelerator (twin: " + std::to_string(last_cycles_) +
        " cycles = " + std::to_string(static_cast<double>(last_cycles_) / hz * 1e3) +
        " ms simulated fabric time at " + std::to_string(static_cast<int>(hz / 1e6)) + " MHz, transfers included)");
  } else {
    Log(site_.kernel + " ran on the " + platform.name() + " accelerator");
  }
}

void KernelFallback::AnnounceSoftware() {
  if (announced_) return;
  announced_ = true;
  Log(site_.kernel + " ran in software (" + software_reason_ + ")");
}

}  // namespace covis::accel
