#include "sw/fast/fast_detector.h"

#include <utility>

#include "sw/accel/accelerator.h"
#include "sw/fast/fast_accel_engine.h"

namespace covis {

void FastDetectorOptions::Check() const {
  fast.Check();
  accel.Check();
}

std::unique_ptr<FastDetector> FastDetector::Create(const FastDetectorOptions& options,
                                                   std::shared_ptr<accel::Accelerator> accelerator) {
  if (!accelerator) accelerator = accel::Accelerator::Create(options.accel);  // checks options.accel
  return std::make_unique<FastAccelEngine>(options.fast, std::move(accelerator));  // checks options.fast
}

}  // namespace covis
