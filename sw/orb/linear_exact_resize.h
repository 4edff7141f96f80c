#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace covis {

// One axis of an INTER_LINEAR_EXACT resize: output coordinate d reads source samples index0[d] and index1[d] with
// Q8 weights 256 - weight1[d] and weight1[d]. Outside the source the edge sample is copied (index0 == index1,
// weight1 == 0). These are per-level constants: the host computes them once (in double, as OpenCV does) and the
// kernel only does the integer arithmetic.
struct LinearExactAxis {
  std::vector<int32_t> index0;
  std::vector<int32_t> index1;
  std::vector<uint16_t> weight1;  // 0..256
};

// The weights OpenCV's bit-exact linear resize uses for src -> dst samples: fval = (d + 0.5) * (1 / (dst/src)) - 0.5,
// i = floor(fval), weight1 = round_half_even((fval - i) * 256). Throws InputError for sizes < 1.
LinearExactAxis MakeLinearExactAxis(int src_size, int dst_size);

// Integer INTER_LINEAR_EXACT resize of an 8-bit grey image: horizontal pass to Q8, vertical pass to Q16, output
// (v + 2^15) >> 16. Bit-exact with cv::resize(src, dst, size, 0, 0, INTER_LINEAR_EXACT) for downscaling.
// Throws InputError for a non-CV_8UC1 image or an empty size.
cv::Mat ResizeLinearExact(const cv::Mat& src, cv::Size size);

}  // namespace covis
