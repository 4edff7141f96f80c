#include "drivers/orb/accelerated_orb.h"

#include <algorithm>
#include <iostream>

#include "sim/pl/pl_twin.h"
#include "drivers/device/errors.h"

namespace covis::drivers {

AcceleratedOrb::AcceleratedOrb(const AccelOptions& options, const OrbDriverOptions& driver_options)
    : options_(options), driver_options_(driver_options) {
  if (options_.sim.twin.top == sim::PlTwinOptions{}.top) options_.sim.twin.top = kOrbTwinTop;
  options_.Check();
  driver_options_.timeout = options_.timeout;
  driver_options_.Check();
  try {
    if (options_.backend == AccelBackend::kSim) {
      const auto tops = sim::AvailableTwinTops();
      if (std::find(tops.begin(), tops.end(), options_.sim.twin.top) == tops.end()) {
        std::string names;
        for (const auto& t : tops) names += (names.empty() ? "" : ", ") + t;
        throw DeviceError("this build's PL twin has no '" + options_.sim.twin.top + "' top (it has: " + names + ")");
      }
    }
    platform_ = OpenAccelPlatform(options_, driver_options_.level_device, &software_reason_);
    if (platform_) driver_ = std::make_unique<OrbDriver>(*platform_, driver_options_);
  } catch (const DeviceError& e) {
    Fail(e.what());
  }
}

AcceleratedOrb::AcceleratedOrb(std::unique_ptr<Platform> platform, const AccelOptions& options,
                               const OrbDriverOptions& driver_options)
    : options_(options), driver_options_(driver_options), platform_(std::move(platform)) {
  driver_options_.timeout = options_.timeout;
  driver_options_.Check();
  if (!platform_) throw InputError("AcceleratedOrb: no platform given");
  software_reason_ = platform_->name();
  try {
    driver_ = std::make_unique<OrbDriver>(*platform_, driver_options_);
  } catch (const DeviceError& e) {
    Fail(e.what());
  }
}

AcceleratedOrb::~AcceleratedOrb() = default;

void AcceleratedOrb::Log(const std::string& line) {
  if (options_.log) std::cerr << "covis: " << line << "\n";
}

void AcceleratedOrb::Fail(const std::string& what) {
  const std::string reset = ResetAfterFault(
      options_, platform_.get(), driver_ ? std::function<void()>([this] { driver_->SoftReset(); }) : nullptr,
      "interrupts acknowledged (no reset line)");
  Log("warning: ORB accelerator failed: " + what + "; " + reset + "; ORB runs in software from now on");
  driver_.reset();
  software_reason_ = "accelerator failed";
  last_reason_ = what;
  announced_ = true;  // the warning said which runs
}

OrbFeatures AcceleratedOrb::Extract(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options) {
  last_reason_.clear();
  if (driver_) {
    try {
      OrbFeatures features = driver_->Extract(gray, mask, options);
      last_backend_ = platform_->name();
      if (!announced_) {
        const OrbRunStats& s = driver_->last_run();
        if (s.clock_hz > 0) {
          Log("ORB ran on the " + last_backend_ + " accelerator (twin: " + std::to_string(s.cycles) + " cycles = " +
              std::to_string(s.fabric_seconds() * 1e3) + " ms simulated fabric time at " +
              std::to_string(static_cast<int>(s.clock_hz / 1e6)) + " MHz, transfers included)");
        } else {
          Log("ORB ran on the " + last_backend_ + " accelerator");
        }
        announced_ = true;
      }
      return features;
    } catch (const DeviceError& e) {
      Fail(e.what());
    }
  }
  OrbFeatures features = ExtractOrbGolden(gray, mask, options);
  last_backend_ = "software";
  if (!announced_) {
    Log("ORB ran in software (" + software_reason_ + ")");
    announced_ = true;
  }
  return features;
}

AccelRunStats AcceleratedOrb::last_run() const {
  if (driver_ && last_backend_ != "software" && !last_backend_.empty()) return driver_->last_accel_run();
  return AccelRunStats{};
}

OrbRunStats AcceleratedOrb::last_driver_run() const {
  if (driver_ && last_backend_ != "software" && !last_backend_.empty()) return driver_->last_run();
  return OrbRunStats{};
}

}  // namespace covis::drivers
