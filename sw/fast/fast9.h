#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace covis {

// One FAST-9/16 corner after non-maximum suppression. The score is the largest threshold at which the pixel is
// still a corner, exactly as cv::FAST reports it in KeyPoint::response.
struct FastCorner {
  int32_t x = 0;
  int32_t y = 0;
  uint8_t score = 0;

  friend bool operator==(const FastCorner&, const FastCorner&) = default;
};

struct FastOptions {
  int threshold = 20;  // 0..255; compared strictly (brighter: p > v + t, darker: p < v - t)

  // Throws InputError when a field is out of range.
  void Check() const;
};

// The golden model of the FAST accelerator: FAST-9/16 with 3x3 non-maximum suppression on an 8-bit grey image.
// Identical to cv::FAST(image, kps, threshold, true, TYPE_9_16) in positions and scores; corners in raster order.
// Throws InputError for an empty or non-CV_8UC1 image.
std::vector<FastCorner> DetectFast9(const cv::Mat& image, const FastOptions& options);

// The plain per-pixel definition, without any shortcut; the tests hold DetectFast9 to it.
std::vector<FastCorner> DetectFast9Reference(const cv::Mat& image, const FastOptions& options);

// Score of the pixel at (x, y) (3 <= x < cols-3, 3 <= y < rows-3) if it is a corner at `threshold`, else -1.
int Fast9Score(const cv::Mat& image, int x, int y, int threshold);

}  // namespace covis
