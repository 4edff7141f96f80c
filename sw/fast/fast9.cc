#include "sw/fast/fast9.h"

#include <algorithm>
#include <string>

#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/fast/fast9_simd.h"

namespace covis {
namespace {

// Bresenham circle of radius 3, k = 0..15, in the order cv::FAST uses.
constexpr int kRingDx[16] = {0, 1, 2, 3, 3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1};
constexpr int kRingDy[16] = {3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1, 0, 1, 2, 3};

// The largest m such that some 9 contiguous entries of d are all >= m, i.e. max over arcs of the arc minimum.
int MaxArcMin(const int d[16]) {
  int best = -1024;
  for (int start = 0; start < 16; ++start) {
    int m = d[start];
    for (int k = 1; k < 9; ++k) m = std::min(m, d[(start + k) & 15]);
    best = std::max(best, m);
  }
  return best;
}

}  // namespace

void FastOptions::Check() const {
  if (threshold < 0 || threshold > 255) {
    throw InputError("FAST threshold must be in 0..255, got " + std::to_string(threshold));
  }
}

int Fast9Score(const cv::Mat& image, int x, int y, int threshold) {
  const int v = image.at<uint8_t>(y, x);
  int darker[16];    // v - p: positive where the ring pixel is darker than the centre
  int brighter[16];  // p - v
  for (int k = 0; k < 16; ++k) {
    const int p = image.at<uint8_t>(y + kRingDy[k], x + kRingDx[k]);
    darker[k] = v - p;
    brighter[k] = p - v;
  }
  // Corner iff some arc of 9 is strictly beyond the threshold; the score is then the largest threshold for
  // which that still holds: max(arc minimum) - 1.
  const int strongest = std::max(MaxArcMin(darker), MaxArcMin(brighter));
  if (strongest <= threshold) return -1;
  return strongest - 1;
}

std::vector<FastCorner> DetectFast9Reference(const cv::Mat& image, const FastOptions& options) {
  CheckGray8(image, "FAST input");
  options.Check();
  const int rows = image.rows;
  const int cols = image.cols;
  std::vector<FastCorner> corners;
  if (rows < 7 || cols < 7) return corners;
  // -1 marks a non-corner; NMS compares against max(0, neighbour) (non-corners and the border count as 0).
  cv::Mat scores(rows, cols, CV_16S, cv::Scalar(-1));
  for (int y = 3; y < rows - 3; ++y) {
    for (int x = 3; x < cols - 3; ++x) {
      scores.at<int16_t>(y, x) = static_cast<int16_t>(Fast9Score(image, x, y, options.threshold));
    }
  }
  for (int y = 3; y < rows - 3; ++y) {
    for (int x = 3; x < cols - 3; ++x) {
      const int s = scores.at<int16_t>(y, x);
      if (s < 0) continue;
      bool is_max = true;
      for (int dy = -1; dy <= 1 && is_max; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          if ((dx != 0 || dy != 0) && std::max<int>(0, scores.at<int16_t>(y + dy, x + dx)) >= s) {
            is_max = false;
            break;
          }
        }
      }
      if (is_max) corners.push_back({x, y, static_cast<uint8_t>(s)});
    }
  }
  return corners;
}

std::vector<FastCorner> DetectFast9(const cv::Mat& image, const FastOptions& options) {
  CheckGray8(image, "FAST input");
  options.Check();
  return internal::DetectFast9Simd(image, options.threshold);
}

}  // namespace covis
