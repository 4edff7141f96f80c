#pragma once
// A procedurally drawn grey test scene (shapes on a shaded background plus sensor-like noise), so that the demo
// and tests can run FAST with no data file.

#include <cstdint>

#include <opencv2/core.hpp>

namespace covis::sim {

// Deterministic for a given (size, seed). Throws InputError for a side < 1 or > kMaxImageSide.
cv::Mat DrawDemoScene(cv::Size size, uint64_t seed);

}  // namespace covis::sim
