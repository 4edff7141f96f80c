#include "drivers/fast/accelerated_fast.h"

#include <iostream>

#include "sw/core/error.h"

namespace covis::drivers {

AcceleratedFast::AcceleratedFast(const AccelOptions& options, const FastDriverOptions& driver_options)
    : options_(options), driver_options_(driver_options) {
  options_.Check();
  driver_options_.timeout = options_.timeout;
  driver_options_.Check();
  try {
    platform_ = OpenAccelPlatform(options_, driver_options_.accel_device, &software_reason_);
    if (platform_) driver_ = std::make_unique<FastDriver>(*platform_, driver_options_);
  } catch (const DeviceError& e) {
    Fail(e.what());
  }
}

AcceleratedFast::~AcceleratedFast() = default;

void AcceleratedFast::Log(const std::string& line) {
  if (options_.log) std::cerr << "covis: " << line << "\n";
}

void AcceleratedFast::Fail(const std::string& what) {
  std::string reset = "no reset";
  if (options_.reset_line && options_.reset_line()) {
    reset = "PL reset through the reset line";
  } else if (platform_ && platform_->ResetFabric()) {
    reset = "PL reset (" + platform_->name() + ")";
  } else if (driver_) {
    try {
      driver_->SoftReset();
      reset = "DMA soft reset";
    } catch (const DeviceError& e) {
      reset = std::string("soft reset failed too: ") + e.what();
    }
  }
  Log("warning: FAST accelerator failed: " + what + "; " + reset + "; FAST runs in software from now on");
  driver_.reset();
  software_reason_ = "accelerator failed";
  last_reason_ = what;
  announced_ = true;  // the warning said which runs
}

std::vector<FastCorner> AcceleratedFast::Detect(const cv::Mat& image, const FastOptions& options) {
  last_reason_.clear();
  if (driver_) {
    try {
      auto corners = driver_->Detect(image, options);
      last_backend_ = platform_->name();
      if (!announced_) {
        const FastRunStats& s = driver_->last_run();
        if (s.clock_hz > 0) {
          Log("FAST ran on the " + last_backend_ + " accelerator (twin: " + std::to_string(s.cycles) + " cycles = " +
              std::to_string(static_cast<double>(s.cycles) / s.clock_hz * 1e3) + " ms simulated fabric time at " +
              std::to_string(static_cast<int>(s.clock_hz / 1e6)) + " MHz, transfers included)");
        } else {
          Log("FAST ran on the " + last_backend_ + " accelerator");
        }
        announced_ = true;
      }
      return corners;
    } catch (const DeviceError& e) {
      Fail(e.what());
    }
  }
  auto corners = DetectFast9(image, options);
  last_backend_ = "software";
  if (!announced_) {
    Log("FAST ran in software (" + software_reason_ + ")");
    announced_ = true;
  }
  return corners;
}

FastRunStats AcceleratedFast::last_run() const {
  if (driver_ && last_backend_ != "software") return driver_->last_run();
  return FastRunStats{};
}

}  // namespace covis::drivers
