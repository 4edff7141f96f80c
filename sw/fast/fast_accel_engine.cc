#include "sw/fast/fast_accel_engine.h"

#include <mutex>
#include <string>
#include <utility>

#include "drivers/fast/fast_driver.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis {

accel::KernelSite FastKernelSite() { return accel::KernelSite{"FAST", "FAST", "fast_accel", "fast"}; }

FastAccelEngine::FastAccelEngine(const FastOptions& options, std::shared_ptr<accel::Accelerator> accelerator)
    : options_(options), fallback_(std::move(accelerator), FastKernelSite()) {
  options_.Check();
}

FastAccelEngine::~FastAccelEngine() = default;

std::vector<FastCorner> FastAccelEngine::Detect(const cv::Mat& image) {
  CheckGray8(image, "FAST input");  // bad input is bad on every backend
  OpenDriver();
  return fallback_.Run([&](drivers::Platform&) { return DetectOnFabric(image); },
                       [&] { return DetectFast9(image, options_); });
}

// The driver is opened (identity check, DMA reset) before a call's fabric time starts, so that every call counts
// the cycles of its frame alone, the first one too.
void FastAccelEngine::OpenDriver() {
  const std::shared_ptr<accel::Accelerator>& accelerator = fallback_.accelerator();
  if (driver_ && driver_faults_ != fallback_.faults()) driver_.reset();  // the PL was reset after a fault
  if (driver_ || open_error_ || !accelerator) return;
  std::string why;
  drivers::Platform* platform = nullptr;
  try {
    platform = accelerator->PlatformFor(FastKernelSite(), &why);
  } catch (const DeviceError&) {
    return;  // the call meets the same error when it asks for the platform, and falls back there
  }
  if (!platform) return;
  std::lock_guard<std::recursive_mutex> lock(accelerator->fabric_mutex());
  try {
    driver_faults_ = fallback_.faults();
    driver_ = std::make_unique<drivers::FastDriver>(*platform, DriverOptions());
    fallback_.set_soft_reset([this] { driver_->SoftReset(); }, "DMA soft reset");
  } catch (const DeviceError&) {
    open_error_ = std::current_exception();
  }
}

drivers::FastDriverOptions FastAccelEngine::DriverOptions() const {
  const accel::AccelOptions& options = fallback_.accelerator()->options();
  drivers::FastDriverOptions driver;
  driver.timeout = options.timeout;
  // The twin's DMA is built with the length register its options give; the board's has the IP's default.
  if (options.backend == accel::Backend::kSim) driver.dma.length_bits = options.sim.twin.dma_length_bits;
  return driver;
}

std::vector<FastCorner> FastAccelEngine::DetectOnFabric(const cv::Mat& image) {
  if (open_error_) std::rethrow_exception(std::exchange(open_error_, nullptr));
  return ToFastCorners(driver_->Detect(image.data, image.step[0], static_cast<uint32_t>(image.cols),
                                       static_cast<uint32_t>(image.rows), static_cast<uint32_t>(options_.threshold)));
}

}  // namespace covis
