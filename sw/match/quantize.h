#pragma once

// Quantisation of float descriptors (SHOT352 and similar non-negative histograms) to the unsigned 8-bit vectors
// that the exact integer engines (golden, bf, fabric) search with SquaredL2U8. The contract is in
// docs/kernels/match.md, section "Quantisation".

#include <cstdint>

#include <opencv2/core.hpp>

namespace covis::match {

struct QuantizeOptions {
  // q = clamp(floor(v * scale + 0.5), 0, 255), evaluated in double (v * scale is exact in double). SHOT
  // descriptors have unit L2 norm, so their components lie in [0, 1]; a scale above 255 trades saturation of
  // the rare large components for resolution of the many small ones (see docs/kernels/match.md for the
  // measured recall per scale: 384 is the best measured on the PCL tutorial pair).
  double scale = 384.0;

  // Throws covis::InputError unless 0 < scale <= 2^20 and finite.
  void Check() const;
};

struct QuantizeStats {
  int64_t values = 0;
  int64_t saturated_high = 0;  // v * scale rounded above 255
  int64_t clamped_low = 0;     // negative values, quantised to 0
};

// `floats` must be CV_32FC1 with 1..kMaxL2Dims columns (an empty Mat gives an empty result). NaN or infinite
// values are refused with a covis::InputError that names row and column: the caller drops such descriptors
// first (PCL marks descriptors it could not compute with NaN), since no distance to them is meaningful.
cv::Mat QuantizeU8(const cv::Mat& floats, const QuantizeOptions& options, QuantizeStats* stats = nullptr);

// One value, same rule (exposed for tests and the documentation examples).
uint8_t QuantizeValue(float v, double scale);

}  // namespace covis::match
