#pragma once
// FAST-9/16 + 3x3 non-maximum suppression wherever it runs: on the FAST IP (the board or the Verilator twin of the
// PL) or in software, with identical corners. Which one runs is the accelerator options' choice (--accel
// auto|board|sim|off); one log line says which ran, and a device fault warns once, resets the PL and leaves FAST
// in software from then on (accel::KernelFallback). The golden model itself is DetectFast9 (fast9.h).
//
//   FastDetectorOptions options;
//   options.fast.threshold = 30;
//   options.accel.backend = accel::Backend::kSim;
//   std::unique_ptr<FastDetector> fast = FastDetector::Create(options);
//   std::vector<FastCorner> corners = fast->Detect(gray);   // == DetectFast9(gray, options.fast)

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/accel/accel_options.h"
#include "sw/core/accel_stats.h"
#include "sw/fast/fast9.h"

namespace covis {

namespace accel {
class Accelerator;
}

struct FastDetectorOptions {
  FastOptions fast;
  // Where FAST runs; unused when Create is handed an accelerator (its own options rule then).
  accel::AccelOptions accel;

  // InputError naming the bad field (the threshold's range is FastOptions::Check's).
  void Check() const;
};

class FastDetector {
 public:
  // InputError for invalid options. Without `accelerator` the detector makes its own from options.accel; pass one
  // to share the board's DMA memory, the twin and the fault state with the other kernels of a pipeline. Nothing is
  // opened before the first Detect.
  static std::unique_ptr<FastDetector> Create(const FastDetectorOptions& options,
                                              std::shared_ptr<accel::Accelerator> accelerator = {});

  virtual ~FastDetector() = default;

  // The corners of an 8-bit grey image in raster order, identical to DetectFast9(image, options.fast) whichever
  // backend runs. InputError for an empty or non-CV_8UC1 image, on every backend.
  virtual std::vector<FastCorner> Detect(const cv::Mat& image) = 0;

  // Which backend answered the last Detect ("board", "sim" or "software") and, from the twin, its simulated
  // fabric cycles (transfers included) and clock.
  virtual AccelRunStats last_run() const = 0;
  // Why the last Detect fell back to software (empty when it did not).
  virtual const std::string& last_fallback_reason() const = 0;
};

}  // namespace covis
