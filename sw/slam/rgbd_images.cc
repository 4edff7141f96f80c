#include "sw/slam/rgbd_images.h"

#include <cmath>
#include <limits>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis::slam {

cv::Mat DepthToMetres(const cv::Mat& raw_depth, const RgbdCamera& camera) {
  CV_Assert(raw_depth.type() == CV_16UC1);
  // One entry per stored value: the conversion and the validity test become a table look-up.
  std::vector<float> table(65536, std::numeric_limits<float>::quiet_NaN());
  const double inv_scale = 1.0 / camera.depth_scale;
  for (int value = 1; value < 65535; ++value) {
    const double z = value * inv_scale;
    if (z >= camera.min_depth && z <= camera.max_depth) table[static_cast<size_t>(value)] = static_cast<float>(z);
  }
  cv::Mat metres(raw_depth.size(), CV_32FC1);
  for (int v = 0; v < raw_depth.rows; ++v) {
    const uint16_t* in = raw_depth.ptr<uint16_t>(v);
    float* out = metres.ptr<float>(v);
    for (int u = 0; u < raw_depth.cols; ++u) out[u] = table[in[u]];
  }
  return metres;
}

namespace {

std::string SizeText(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

std::string TypeText(const cv::Mat& m) {
  switch (m.depth()) {
    case CV_8U: return "8-bit unsigned";
    case CV_8S: return "8-bit signed";
    case CV_16U: return "16-bit unsigned";
    case CV_16S: return "16-bit signed";
    case CV_32S: return "32-bit integer";
    case CV_32F: return "32-bit float";
    case CV_64F: return "64-bit float";
  }
  return "unknown";
}

cv::Mat ToBgr(const cv::Mat& color, const std::string& what) {
  if (color.depth() != CV_8U) throw InputError(what + ": colour image is " + TypeText(color) + "; expected 8-bit");
  cv::Mat bgr;
  switch (color.channels()) {
    case 1: cv::cvtColor(color, bgr, cv::COLOR_GRAY2BGR); break;
    case 3: bgr = color; break;
    case 4: cv::cvtColor(color, bgr, cv::COLOR_BGRA2BGR); break;
    default: throw InputError(what + ": colour image has " + std::to_string(color.channels()) + " channels; expected 1, 3 or 4");
  }
  return bgr;
}

void CheckRawDepth(const cv::Mat& depth, const std::string& what) {
  if (depth.channels() != 1) {
    throw InputError(what + ": depth image has " + std::to_string(depth.channels()) + " channels; expected one 16-bit channel");
  }
  if (depth.depth() == CV_8U) {
    throw InputError(what + ": depth image is 8-bit; expected 16-bit unsigned (value / depth scale = metres): an 8-bit "
                            "image cannot hold a Kinect's range (was it saved as a visualisation?)");
  }
  if (depth.depth() == CV_32F || depth.depth() == CV_64F) {
    throw InputError(what + ": depth image is " + TypeText(depth) + " (metres?); expected 16-bit unsigned with a depth scale "
                            "(TUM: value / 5000 = metres): convert it with round(metres * scale)");
  }
  if (depth.depth() != CV_16U) throw InputError(what + ": depth image is " + TypeText(depth) + "; expected 16-bit unsigned");
}

}  // namespace

RgbdImages MakeRgbdImages(const cv::Mat& color, const cv::Mat& raw_depth, const RgbdCamera& camera, const std::string& what) {
  if (color.empty()) throw InputError(what + ": colour image is empty");
  if (raw_depth.empty()) throw InputError(what + ": depth image is empty");
  RgbdImages images;
  images.color = ToBgr(color, what);
  CheckRawDepth(raw_depth, what);
  const cv::Size color_size(camera.color.width, camera.color.height), depth_size(camera.depth.width, camera.depth.height);
  if (images.color.size() != color_size || raw_depth.size() != depth_size) {
    throw InputError(what + ": colour " + SizeText(images.color.size()) + " and depth " + SizeText(raw_depth.size()) +
                     " do not match the intrinsics (colour " + SizeText(color_size) + ", depth " + SizeText(depth_size) +
                     "; give the sizes with --color-intrinsics / --depth-intrinsics fx,fy,cx,cy,width,height)");
  }
  cv::cvtColor(images.color, images.gray, cv::COLOR_BGR2GRAY);
  images.raw_depth = raw_depth;
  return images;
}

RgbdImages LoadRgbdImages(const RgbdEntry& entry, const RgbdCamera& camera) {
  const auto read = [&](const std::filesystem::path& file, const char* what) {
    try {
      return ReadImage(file, cv::IMREAD_UNCHANGED);
    } catch (const InputError& e) {
      throw InputError(entry.origin + ": cannot read " + what + " image " + file.string() + " (" + e.what() + ")");
    }
  };
  const cv::Mat color = read(entry.color, "colour");
  const cv::Mat depth = read(entry.depth, "depth");
  return MakeRgbdImages(color, depth, camera, entry.origin + " (" + entry.color.filename().string() + ", " +
                                                  entry.depth.filename().string() + ")");
}

}  // namespace covis::slam
