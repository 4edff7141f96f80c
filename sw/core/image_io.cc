#include "sw/core/image_io.h"

#include <string>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"

namespace covis {
namespace {

std::string DescribeType(const cv::Mat& m) {
  return "depth " + std::to_string(m.elemSize1() * 8) + " bit, " + std::to_string(m.channels()) + " channel(s)";
}

}  // namespace

cv::Mat LoadGray8(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError("image file not found: " + path.string());
  if (std::filesystem::is_directory(path, ec)) throw InputError("expected an image file, got a directory: " + path.string());
  if (!cv::haveImageReader(path.string())) {
    throw InputError("not a readable image (unknown or corrupt format): " + path.string());
  }
  // IMREAD_UNCHANGED so that a 16-bit file is seen as such and refused, not silently scaled to 8 bits.
  cv::Mat raw = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (raw.empty()) throw InputError("could not decode image (corrupt or empty): " + path.string());
  if (raw.depth() != CV_8U) {
    throw InputError("expected an 8-bit image, got " + DescribeType(raw) + ": " + path.string());
  }
  cv::Mat gray;
  switch (raw.channels()) {
    case 1: gray = raw; break;
    case 3: cv::cvtColor(raw, gray, cv::COLOR_BGR2GRAY); break;
    case 4: cv::cvtColor(raw, gray, cv::COLOR_BGRA2GRAY); break;
    default: throw InputError("unsupported channel count " + std::to_string(raw.channels()) + ": " + path.string());
  }
  CheckGray8(gray, path.string().c_str());
  return gray;
}

void CheckGray8(const cv::Mat& image, const char* what) {
  if (image.empty()) throw InputError(std::string("empty image: ") + what);
  if (image.type() != CV_8UC1) {
    throw InputError(std::string("expected an 8-bit single-channel image, got ") + DescribeType(image) + ": " + what);
  }
  if (image.cols > kMaxImageSide || image.rows > kMaxImageSide) {
    throw InputError(std::string("image too large (") + std::to_string(image.cols) + "x" + std::to_string(image.rows) +
                     ", the limit is " + std::to_string(kMaxImageSide) + " per side): " + what);
  }
}

}  // namespace covis
