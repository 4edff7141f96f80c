#pragma once
// ORB extraction that runs on the two ORB IPs when it can and in the golden software model otherwise, with
// identical results. Backend per AccelOptions (drivers/accel/accel.h); in the twin the PL top is "orb" (when the
// caller left sim.twin.top at its default). One log line (stderr) says which ran, the first time; a device fault
// prints a warning, resets the PL (reset line, else platform reset, else the IPs' acknowledge) and the call — and
// every later call of this object — runs in software.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/accel/accel.h"
#include "drivers/orb/orb_driver.h"
#include "sw/core/accel_stats.h"
#include "sw/orb/orb_golden.h"

namespace covis::drivers {

class AcceleratedOrb {
 public:
  explicit AcceleratedOrb(const AccelOptions& options, const OrbDriverOptions& driver_options = {});
  // On a platform the caller made (a test double, a platform shared with other drivers); options.backend is
  // ignored.
  AcceleratedOrb(std::unique_ptr<Platform> platform, const AccelOptions& options,
                 const OrbDriverOptions& driver_options = {});
  ~AcceleratedOrb();

  // == ExtractOrbGolden(gray, mask, options) whichever backend runs. InputError for bad input on every backend.
  OrbFeatures Extract(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options);

  // "board", "sim" or "software" for the last call.
  const std::string& last_backend() const { return last_backend_; }
  // Why the last call fell back to software (empty when it did not).
  const std::string& last_fallback_reason() const { return last_reason_; }
  // Cost of the last call: fabric cycles and per-level phases on the twin, backend "software" otherwise.
  AccelRunStats last_run() const;
  // The driver's detailed record of the last accelerated call (empty after a software call).
  OrbRunStats last_driver_run() const;
  Platform* platform() { return platform_.get(); }
  bool accelerated() const { return driver_ != nullptr; }

 private:
  void Log(const std::string& line);
  void Fail(const std::string& what);

  AccelOptions options_;
  OrbDriverOptions driver_options_;
  std::unique_ptr<Platform> platform_;
  std::unique_ptr<OrbDriver> driver_;
  bool announced_ = false;
  std::string software_reason_;
  std::string last_backend_;
  std::string last_reason_;
};

// The PL top AcceleratedOrb asks the twin for.
inline constexpr const char* kOrbTwinTop = "orb";

}  // namespace covis::drivers
