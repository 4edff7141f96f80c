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
  const std::string reset = ResetAfterFault(
      options_, platform_.get(), driver_ ? std::function<void()>([this] { driver_->SoftReset(); }) : nullptr,
      "DMA soft reset");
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
