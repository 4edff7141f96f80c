#include "drivers/accel/accel_fallback.h"

#include <iostream>
#include <utility>

namespace covis::drivers {

AccelFallback::AccelFallback(const AccelOptions& options, std::string kernel, std::string subject)
    : options_(options), kernel_(std::move(kernel)), subject_(std::move(subject)) {}

void AccelFallback::Log(const std::string& line) const {
  if (options_.log) std::cerr << "covis: " << line << "\n";
}

void AccelFallback::Fail(Platform* platform, const std::function<void()>& soft_reset,
                         const std::string& soft_reset_name, const std::string& what) {
  const std::string reset = ResetAfterFault(options_, platform, soft_reset, soft_reset_name);
  Log("warning: " + kernel_ + " accelerator failed: " + what + "; " + reset + "; " + subject_ +
      " runs in software from now on");
  software_reason_ = "accelerator failed";
  last_reason_ = what;
  announced_ = true;  // the warning said which runs
}

void AccelFallback::AnnounceAccelerated(const std::string& backend, uint64_t cycles, double clock_hz) {
  if (announced_) return;
  if (clock_hz > 0) {
    Log(kernel_ + " ran on the " + backend + " accelerator (twin: " + std::to_string(cycles) + " cycles = " +
        std::to_string(static_cast<double>(cycles) / clock_hz * 1e3) + " ms simulated fabric time at " +
        std::to_string(static_cast<int>(clock_hz / 1e6)) + " MHz, transfers included)");
  } else {
    Log(kernel_ + " ran on the " + backend + " accelerator");
  }
  announced_ = true;
}

void AccelFallback::AnnounceSoftware() {
  if (announced_) return;
  Log(kernel_ + " ran in software (" + software_reason_ + ")");
  announced_ = true;
}

}  // namespace covis::drivers
