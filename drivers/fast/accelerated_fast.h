#pragma once
// FAST-9/16 + NMS that runs on the accelerator when it can and in software otherwise, with identical results.
// Backend per AccelOptions (drivers/accel/accel.h). One log line (stderr) says which ran, the first time; a device
// fault prints a warning, resets the PL (reset line, else platform reset, else the IPs' soft resets) and the
// call — and every later call of this object — runs in software.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/accel/accel.h"
#include "drivers/accel/accel_fallback.h"
#include "drivers/fast/fast_driver.h"
#include "sw/fast/fast9.h"

namespace covis::drivers {

class AcceleratedFast {
 public:
  explicit AcceleratedFast(const AccelOptions& options, const FastDriverOptions& driver_options = {});
  ~AcceleratedFast();

  std::vector<FastCorner> Detect(const cv::Mat& image, const FastOptions& options);

  // "board", "sim" or "software" for the last call.
  const std::string& last_backend() const { return last_backend_; }
  // Why the last call fell back to software (empty when it did not).
  const std::string& last_fallback_reason() const { return fallback_.last_reason(); }
  // Fabric cost of the last accelerated call (zero cycles on the board or in software).
  FastRunStats last_run() const;
  Platform* platform() { return platform_.get(); }

 private:
  void Fail(const std::string& what);

  AccelOptions options_;
  FastDriverOptions driver_options_;
  AccelFallback fallback_;
  std::unique_ptr<Platform> platform_;
  std::unique_ptr<FastDriver> driver_;
  std::string last_backend_;
};

}  // namespace covis::drivers
