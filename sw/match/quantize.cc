#include "sw/match/quantize.h"

#include <cmath>
#include <sstream>

#include "sw/core/error.h"
#include "sw/match/knn_types.h"

namespace covis::match {

void QuantizeOptions::Check() const {
  if (!std::isfinite(scale) || scale <= 0.0 || scale > 1048576.0) {
    std::ostringstream msg;
    msg << "QuantizeOptions.scale must be finite and in (0, 2^20], got " << scale;
    throw InputError(msg.str());
  }
}

uint8_t QuantizeValue(float v, double scale) {
  const double x = std::floor(static_cast<double>(v) * scale + 0.5);
  if (x <= 0.0) return 0;
  if (x >= 255.0) return 255;
  return static_cast<uint8_t>(x);
}

cv::Mat QuantizeU8(const cv::Mat& floats, const QuantizeOptions& options, QuantizeStats* stats) {
  options.Check();
  if (floats.empty()) return cv::Mat(0, floats.cols, CV_8UC1);
  if (floats.type() != CV_32FC1) {
    throw InputError("QuantizeU8: float descriptors must be CV_32FC1 (one descriptor per row), got type " +
                     cv::typeToString(floats.type()));
  }
  if (floats.cols > kMaxL2Dims) {
    throw InputError("QuantizeU8: descriptors have " + std::to_string(floats.cols) + " dimensions, at most " +
                     std::to_string(kMaxL2Dims) + " are supported");
  }
  cv::Mat out(floats.rows, floats.cols, CV_8UC1);
  QuantizeStats s;
  for (int r = 0; r < floats.rows; ++r) {
    const float* in = floats.ptr<float>(r);
    uint8_t* q = out.ptr<uint8_t>(r);
    for (int c = 0; c < floats.cols; ++c) {
      const float v = in[c];
      if (!std::isfinite(v)) {
        std::ostringstream msg;
        msg << "QuantizeU8: descriptor " << r << " has a non-finite value (" << v << ") in dimension " << c
            << "; drop non-finite descriptors before matching";
        throw InputError(msg.str());
      }
      if (v < 0.0f) ++s.clamped_low;
      else if (std::floor(static_cast<double>(v) * options.scale + 0.5) > 255.0) ++s.saturated_high;
      q[c] = QuantizeValue(v, options.scale);
    }
  }
  s.values = static_cast<int64_t>(floats.rows) * floats.cols;
  if (stats) *stats = s;
  return out;
}

}  // namespace covis::match
