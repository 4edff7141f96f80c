#include "sim/fast/demo_scene.h"

#include <random>
#include <string>

#include <opencv2/imgproc.hpp>

#include "drivers/device/errors.h"
#include "sw/core/image_io.h"

namespace covis::sim {

cv::Mat DrawDemoScene(cv::Size size, uint64_t seed) {
  if (size.width < 1 || size.height < 1 || size.width > kMaxImageSide || size.height > kMaxImageSide) {
    throw InputError("demo scene size " + std::to_string(size.width) + "x" + std::to_string(size.height) +
                     ": each side must be 1.." + std::to_string(kMaxImageSide));
  }
  std::mt19937_64 rng(seed);
  auto uniform = [&](int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<uint64_t>(hi - lo + 1)); };

  cv::Mat img(size, CV_8UC1);
  // Shaded background: a slow diagonal ramp, so flat regions are not perfectly flat.
  for (int y = 0; y < size.height; ++y) {
    uint8_t* row = img.ptr<uint8_t>(y);
    for (int x = 0; x < size.width; ++x) row[x] = static_cast<uint8_t>(70 + (60 * (x + y)) / (size.width + size.height));
  }
  const int extent = std::max(size.width, size.height);
  const int shapes = std::max(4, size.area() / 4000);
  for (int i = 0; i < shapes; ++i) {
    const cv::Point c(uniform(0, size.width - 1), uniform(0, size.height - 1));
    const int r = uniform(2, std::max(3, extent / 12));
    const cv::Scalar colour(uniform(0, 255));
    switch (i % 4) {
      case 0:
        cv::rectangle(img, c, c + cv::Point(r, uniform(2, r + 2)), colour, cv::FILLED);
        break;
      case 1:
        cv::circle(img, c, r / 2 + 1, colour, cv::FILLED);
        break;
      case 2: {
        const std::vector<cv::Point> tri = {c, c + cv::Point(r, uniform(-r, r)), c + cv::Point(uniform(-r, r), r)};
        cv::fillPoly(img, std::vector<std::vector<cv::Point>>{tri}, colour);
        break;
      }
      default:
        cv::line(img, c, c + cv::Point(uniform(-r, r), uniform(-r, r)), colour, uniform(1, 3));
        break;
    }
  }
  // Mild noise: +-3 grey levels.
  for (int y = 0; y < size.height; ++y) {
    uint8_t* row = img.ptr<uint8_t>(y);
    for (int x = 0; x < size.width; ++x) row[x] = cv::saturate_cast<uint8_t>(row[x] + uniform(-3, 3));
  }
  return img;
}

}  // namespace covis::sim
