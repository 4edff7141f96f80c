#include "sw/orb/gaussian_blur7.h"

#include <cstdint>
#include <vector>

#include "sw/core/error.h"

namespace covis {
namespace {

// Reflect-101: -1 -> 1, n -> n-2.
int Reflect101(int i, int n) {
  if (i < 0) return -i;
  if (i >= n) return 2 * n - 2 - i;
  return i;
}

// Horizontal pass of one row into Q8. The row is first copied with its 3-pixel reflected margins so the inner loop
// has no branches and vectorises.
void HorizontalQ8(const uint8_t* __restrict src, int w, uint8_t* __restrict padded, uint16_t* __restrict out) {
  for (int i = -3; i < 0; ++i) padded[i + 3] = src[Reflect101(i, w)];
  for (int x = 0; x < w; ++x) padded[x + 3] = src[x];
  for (int i = w; i < w + 3; ++i) padded[i + 3] = src[Reflect101(i, w)];
  for (int x = 0; x < w; ++x) {
    const uint8_t* p = padded + x;
    out[x] = static_cast<uint16_t>(18 * (p[0] + p[6]) + 34 * (p[1] + p[5]) + 48 * (p[2] + p[4]) + 56 * p[3]);
  }
}

}  // namespace

cv::Mat GaussianBlur7(const cv::Mat& image) {
  if (image.empty() || image.type() != CV_8UC1) throw InputError("blur: input must be a non-empty CV_8UC1 image");
  const int w = image.cols;
  const int h = image.rows;
  if (w < 4 || h < 4) {
    throw InputError("blur: image " + std::to_string(w) + "x" + std::to_string(h) + " is smaller than 4x4");
  }
  cv::Mat out(h, w, CV_8UC1);
  // A ring of 7 horizontally filtered rows: the line buffer of the streaming version.
  std::vector<uint16_t> ring(static_cast<size_t>(7) * w);
  std::vector<int> ring_row(7, -1000);
  std::vector<uint8_t> padded(w + 6);
  auto row_q8 = [&](int y) -> const uint16_t* {
    const int sy = Reflect101(y, h);
    const int slot = ((sy % 7) + 7) % 7;
    uint16_t* dst = ring.data() + static_cast<size_t>(slot) * w;
    if (ring_row[slot] != sy) {
      HorizontalQ8(image.ptr<uint8_t>(sy), w, padded.data(), dst);
      ring_row[slot] = sy;
    }
    return dst;
  };
  for (int y = 0; y < h; ++y) {
    const uint16_t* __restrict r[7];
    for (int k = 0; k < 7; ++k) r[k] = row_q8(y + k - 3);
    uint8_t* __restrict d = out.ptr<uint8_t>(y);
    for (int x = 0; x < w; ++x) {
      const uint32_t v = 18u * (uint32_t(r[0][x]) + r[6][x]) + 34u * (uint32_t(r[1][x]) + r[5][x]) +
                         48u * (uint32_t(r[2][x]) + r[4][x]) + 56u * uint32_t(r[3][x]);
      d[x] = static_cast<uint8_t>((v + (1u << 15)) >> 16);
    }
  }
  return out;
}

}  // namespace covis
