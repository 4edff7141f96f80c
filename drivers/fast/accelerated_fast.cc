#include "drivers/fast/accelerated_fast.h"

#include "drivers/device/errors.h"

namespace covis::drivers {

AcceleratedFast::AcceleratedFast(const AccelOptions& options, const FastDriverOptions& driver_options)
    : options_(options), driver_options_(driver_options), fallback_(options, "FAST", "FAST") {
  options_.Check();
  driver_options_.timeout = options_.timeout;
  driver_options_.Check();
  try {
    platform_ = OpenAccelPlatform(options_, driver_options_.accel_device, fallback_.mutable_software_reason());
    if (platform_) driver_ = std::make_unique<FastDriver>(*platform_, driver_options_);
  } catch (const DeviceError& e) {
    Fail(e.what());
  }
}

AcceleratedFast::~AcceleratedFast() = default;

void AcceleratedFast::Fail(const std::string& what) {
  fallback_.Fail(platform_.get(), driver_ ? std::function<void()>([this] { driver_->SoftReset(); }) : nullptr,
                 "DMA soft reset", what);
  driver_.reset();
}

std::vector<FastCorner> AcceleratedFast::Detect(const cv::Mat& image, const FastOptions& options) {
  fallback_.BeginCall();
  if (driver_) {
    try {
      auto corners = driver_->Detect(image, options);
      last_backend_ = platform_->name();
      fallback_.AnnounceAccelerated(last_backend_, driver_->last_run().cycles, driver_->last_run().clock_hz);
      return corners;
    } catch (const DeviceError& e) {
      Fail(e.what());
    }
  }
  auto corners = DetectFast9(image, options);
  last_backend_ = "software";
  fallback_.AnnounceSoftware();
  return corners;
}

FastRunStats AcceleratedFast::last_run() const {
  if (driver_ && last_backend_ != "software") return driver_->last_run();
  return FastRunStats{};
}

}  // namespace covis::drivers
