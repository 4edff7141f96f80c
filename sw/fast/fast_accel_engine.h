#pragma once
// The FastDetector that FastDetector::Create makes: the FAST IP through its driver (drivers/fast) on the platform
// the Accelerator gives FAST, and the golden model DetectFast9 where there is none or after a fault, both through
// accel::KernelFallback. Everything the driver does not know — images, corners, the threshold's range — is here.

#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "drivers/fast/fast_records.h"
#include "sw/accel/kernel_fallback.h"
#include "sw/fast/fast_detector.h"

namespace covis {

namespace drivers {
class FastDriver;
struct FastDriverOptions;
}  // namespace drivers

// Where FAST's IP lives: control device fast_accel (with fast_dma and fast_framer), PL top "fast" of the twin.
accel::KernelSite FastKernelSite();

// The IP's records as corners, in the same order (also for the cosimulation tools, which compare them with the
// golden model's).
inline std::vector<FastCorner> ToFastCorners(const std::vector<drivers::FastRecord>& records) {
  std::vector<FastCorner> corners;
  corners.reserve(records.size());
  for (const drivers::FastRecord& r : records) {
    corners.push_back(FastCorner{static_cast<int32_t>(r.x), static_cast<int32_t>(r.y), static_cast<uint8_t>(r.score)});
  }
  return corners;
}

class FastAccelEngine final : public FastDetector {
 public:
  // InputError for an invalid threshold. A null accelerator means software only.
  FastAccelEngine(const FastOptions& options, std::shared_ptr<accel::Accelerator> accelerator);
  ~FastAccelEngine() override;

  std::vector<FastCorner> Detect(const cv::Mat& image) override;
  AccelRunStats last_run() const override { return fallback_.LastRun(); }
  const std::string& last_fallback_reason() const override { return fallback_.last_reason(); }

 private:
  void OpenDriver();
  drivers::FastDriverOptions DriverOptions() const;
  std::vector<FastCorner> DetectOnFabric(const cv::Mat& image);

  FastOptions options_;
  accel::KernelFallback fallback_;
  std::unique_ptr<drivers::FastDriver> driver_;
  // A DeviceError of opening the driver, raised again inside the next call so that the fallback handles it.
  std::exception_ptr open_error_;
  int driver_faults_ = 0;  // fallback_.faults() when driver_ was opened
};

}  // namespace covis
