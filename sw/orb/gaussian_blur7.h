#pragma once

#include <opencv2/core.hpp>

namespace covis {

// The descriptor pre-filter: separable 7-tap kernel [18, 34, 48, 56, 48, 34, 18] / 256, horizontal pass to Q8
// (16-bit), vertical pass to Q16 (32-bit), output (v + 2^15) >> 16, reflect-101 at the image border.
// Bit-exact with cv::GaussianBlur(image, out, Size(7, 7), 2, 2, BORDER_REFLECT_101) on a whole (non-ROI) 8-bit Mat.
// Throws InputError for a non-CV_8UC1 image or one smaller than 4x4 (reflect-101 of radius 3 needs 4 samples).
cv::Mat GaussianBlur7(const cv::Mat& image);

inline constexpr int kGaussian7Taps[7] = {18, 34, 48, 56, 48, 34, 18};

}  // namespace covis
