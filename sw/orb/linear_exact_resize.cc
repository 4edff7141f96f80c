#include "sw/orb/linear_exact_resize.h"

#include <cmath>
#include <string>

#include "sw/core/error.h"

namespace covis {

LinearExactAxis MakeLinearExactAxis(int src_size, int dst_size) {
  if (src_size < 1 || dst_size < 1) {
    throw InputError("linear resize: sizes must be positive, got " + std::to_string(src_size) + " -> " +
                     std::to_string(dst_size));
  }
  LinearExactAxis axis;
  axis.index0.resize(dst_size);
  axis.index1.resize(dst_size);
  axis.weight1.resize(dst_size);
  // OpenCV derives the step from the inverse scale it was given (dst/src), not from src/dst directly; the two can
  // differ in the last bit, which moves a weight across a rounding boundary.
  const double inv_scale = static_cast<double>(dst_size) / src_size;
  const double scale = 1.0 / inv_scale;
  for (int d = 0; d < dst_size; ++d) {
    const double centre = d + 0.5;
    const double scaled = scale * centre;  // separate statements: no fused multiply-add may change the rounding
    const double fval = scaled - 0.5;
    const int ival = static_cast<int>(std::floor(fval));
    if (ival >= 0 && src_size > 1 && ival < src_size - 1) {
      axis.index0[d] = ival;
      axis.index1[d] = ival + 1;
      const double frac = (fval - ival) * 256.0;
      axis.weight1[d] = static_cast<uint16_t>(std::nearbyint(frac));  // default rounding mode: half to even
    } else {
      const int edge = ival < 0 ? 0 : src_size - 1;
      axis.index0[d] = edge;
      axis.index1[d] = edge;
      axis.weight1[d] = 0;
    }
  }
  return axis;
}

cv::Mat ResizeLinearExact(const cv::Mat& src, cv::Size size) {
  if (src.empty() || src.type() != CV_8UC1) throw InputError("linear resize: input must be a non-empty CV_8UC1 image");
  if (size.width < 1 || size.height < 1) {
    throw InputError("linear resize: output size must be positive, got " + std::to_string(size.width) + "x" +
                     std::to_string(size.height));
  }
  const LinearExactAxis ax = MakeLinearExactAxis(src.cols, size.width);
  const LinearExactAxis ay = MakeLinearExactAxis(src.rows, size.height);
  cv::Mat dst(size, CV_8UC1);
  const int w = size.width;
  // Two Q8 row buffers (the source rows the current output row interpolates); a source row is filtered
  // horizontally once even when several output rows use it, as a streaming line buffer would.
  std::vector<uint16_t> rows[2] = {std::vector<uint16_t>(w), std::vector<uint16_t>(w)};
  int held[2] = {-1, -1};
  auto horizontal = [&](int sy, std::vector<uint16_t>& out) {
    const uint8_t* s = src.ptr<uint8_t>(sy);
    const int32_t* i0 = ax.index0.data();
    const int32_t* i1 = ax.index1.data();
    const uint16_t* w1 = ax.weight1.data();
    uint16_t* o = out.data();
    for (int x = 0; x < w; ++x) {
      o[x] = static_cast<uint16_t>(s[i0[x]] * (256 - w1[x]) + s[i1[x]] * w1[x]);
    }
  };
  auto fetch = [&](int sy) -> const uint16_t* {
    for (int k = 0; k < 2; ++k)
      if (held[k] == sy) return rows[k].data();
    // Evict the older row: source rows advance monotonically, so the older one is never the partner of the row
    // being fetched.
    const int slot = (held[0] < held[1]) ? 0 : 1;
    horizontal(sy, rows[slot]);
    held[slot] = sy;
    return rows[slot].data();
  };
  for (int y = 0; y < size.height; ++y) {
    const int y0 = ay.index0[y];
    const int y1 = ay.index1[y];
    const uint32_t c1 = ay.weight1[y];
    const uint32_t c0 = 256 - c1;
    const uint16_t* r0 = fetch(y0);
    const uint16_t* r1 = fetch(y1);
    uint8_t* d = dst.ptr<uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      const uint32_t v = r0[x] * c0 + r1[x] * c1;
      d[x] = static_cast<uint8_t>((v + (1u << 15)) >> 16);
    }
  }
  return dst;
}

}  // namespace covis
