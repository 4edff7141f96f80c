#include "sim/fast/fast_frame.h"

#include <string>

#include "drivers/device/errors.h"

namespace covis::sim {

std::vector<drivers::FastPixel> PackFrame(const cv::Mat& gray) {
  if (gray.empty()) throw InputError("FAST accelerator input: empty image");
  if (gray.type() != CV_8UC1) {
    throw InputError("FAST accelerator input: expected an 8-bit single-channel image, got type " +
                     std::to_string(gray.type()));
  }
  return drivers::PackFastFrame(gray.data, gray.step[0], static_cast<uint32_t>(gray.cols),
                                static_cast<uint32_t>(gray.rows));
}

}  // namespace covis::sim
