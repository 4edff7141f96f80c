#include "sw/orb/harris_score.h"

namespace covis {

HarrisSums HarrisWindowSums(const cv::Mat& level, int x, int y) {
  const int step = static_cast<int>(level.step1());
  HarrisSums s;
  int32_t a = 0, b = 0, c = 0;  // 49 * 1020^2 < 2^26: 32-bit accumulators suffice
  for (int dy = -3; dy <= 3; ++dy) {
    const uint8_t* row = level.ptr<uint8_t>(y + dy);
    for (int dx = -3; dx <= 3; ++dx) {
      const uint8_t* p = row + x + dx;
      const int ix = (p[1] - p[-1]) * 2 + (p[-step + 1] - p[-step - 1]) + (p[step + 1] - p[step - 1]);
      const int iy = (p[step] - p[-step]) * 2 + (p[step - 1] - p[-step - 1]) + (p[step + 1] - p[-step + 1]);
      a += ix * ix;
      b += iy * iy;
      c += ix * iy;
    }
  }
  s.a = a;
  s.b = b;
  s.c = c;
  return s;
}

int64_t HarrisScore(const cv::Mat& level, int x, int y) { return HarrisScoreFromSums(HarrisWindowSums(level, x, y)); }

float HarrisScoreToResponse(int64_t score) {
  const double scale = 1.0 / (4.0 * 7.0 * 255.0);
  const double s4 = scale * scale * scale * scale;
  return static_cast<float>(static_cast<double>(score) / 25.0 * s4);
}

}  // namespace covis
