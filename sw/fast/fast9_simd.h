#pragma once
// The fast path behind covis::DetectFast9 (internal; use fast9.h).

#include <vector>

#include <opencv2/core.hpp>

#include "sw/fast/fast9.h"

namespace covis::internal {

// FAST-9/16 + 3x3 NMS with OpenCV universal intrinsics (SSE2/AVX2 on x86, NEON on ARM; scalar when !CV_SIMD).
// `image` is a non-empty CV_8UC1 Mat (any step), 0 <= threshold <= 255: the caller checks.
std::vector<FastCorner> DetectFast9Simd(const cv::Mat& image, int threshold);

// Pixels per block of the compiled path: the SIMD lane count (16 for SSE2/NEON), or 1 for the scalar path.
int Fast9SimdLanes();

}  // namespace covis::internal
