#pragma once

#include <cstdint>

#include <opencv2/core.hpp>

namespace covis {

// The structure-tensor sums cv::ORB's Harris step accumulates over the 7x7 window centred on (x, y), with the
// 3x3 Sobel-like gradients Ix = 2(p[x+1] - p[x-1]) + (up-right - up-left) + (down-right - down-left), Iy likewise.
struct HarrisSums {
  int64_t a = 0;  // sum Ix^2
  int64_t b = 0;  // sum Iy^2
  int64_t c = 0;  // sum Ix*Iy
};

HarrisSums HarrisWindowSums(const cv::Mat& level, int x, int y);

// The exact integer Harris ranking for k = 0.04: 25 (ab - c^2) - (a + b)^2 = 25 * (det - 0.04 trace^2).
// |a|, |b|, |c| < 2^26 so every term fits in 64 bits. (x, y) must be >= 4 px inside the level.
int64_t HarrisScore(const cv::Mat& level, int x, int y);
inline int64_t HarrisScoreFromSums(const HarrisSums& s) {
  return 25 * (s.a * s.b - s.c * s.c) - (s.a + s.b) * (s.a + s.b);
}

// cv::ORB's float response for the same window, (ab - c^2 - 0.04 (a+b)^2) / (4*7*255)^4, computed from the integer
// score at the API boundary: score / 25 * (1 / (4*7*255))^4 as float.
float HarrisScoreToResponse(int64_t score);

}  // namespace covis
