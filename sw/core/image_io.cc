#include "sw/core/image_io.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"

namespace covis {
namespace {

std::string DescribeType(const cv::Mat& m) {
  return "depth " + std::to_string(m.elemSize1() * 8) + " bit, " + std::to_string(m.channels()) + " channel(s)";
}

uint32_t BigEndian(const unsigned char* p, int bytes) {
  uint32_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | p[i];
  return v;
}

uint32_t LittleEndian(const unsigned char* p, int bytes) {
  uint32_t v = 0;
  for (int i = bytes - 1; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}

// JPEG: the frame header (SOF0..SOF15 but DHT, JPG and DAC) holds height and width; markers before it are skipped
// by their lengths.
std::optional<cv::Size> JpegSize(std::ifstream& in, const std::string& name) {
  in.seekg(2);
  unsigned char m[9];
  for (int markers = 0; markers < 1000; ++markers) {
    if (!in.read(reinterpret_cast<char*>(m), 4)) break;
    if (m[0] != 0xFF) break;
    const unsigned marker = m[1];
    const uint32_t length = BigEndian(m + 2, 2);
    if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC) {
      if (!in.read(reinterpret_cast<char*>(m), 5)) break;
      return cv::Size(static_cast<int>(BigEndian(m + 3, 2)), static_cast<int>(BigEndian(m + 1, 2)));
    }
    if (length < 2) break;
    in.seekg(length - 2, std::ios::cur);
  }
  throw InputError("corrupt JPEG header (no frame size found): " + name);
}

// PNM: "P1".."P6", then width and height as text, with '#' comments between.
std::optional<cv::Size> PnmSize(std::ifstream& in, const std::string& name) {
  in.seekg(2);
  long long values[2] = {0, 0};
  for (long long& v : values) {
    int c = in.get();
    for (int skipped = 0; c != EOF && (std::isspace(c) || c == '#') && skipped < 4096; ++skipped) {
      if (c == '#') {
        while (c != EOF && c != '\n') c = in.get();
      }
      c = in.get();
    }
    int digits = 0;
    for (; c != EOF && std::isdigit(c) && digits < 10; ++digits, c = in.get()) v = v * 10 + (c - '0');
    if (digits == 0 || digits == 10) throw InputError("corrupt PNM header (width / height): " + name);
  }
  return cv::Size(static_cast<int>(std::min<long long>(values[0], 1 << 30)),
                  static_cast<int>(std::min<long long>(values[1], 1 << 30)));
}

}  // namespace

std::optional<cv::Size> ImageHeaderSize(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot open image file: " + path.string());
  unsigned char h[26] = {};
  in.read(reinterpret_cast<char*>(h), sizeof(h));
  const std::streamsize got = in.gcount();
  in.clear();
  const std::string name = path.string();
  static const unsigned char kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (got >= 8 && std::equal(kPng, kPng + 8, h)) {
    if (got < 24 || std::string(reinterpret_cast<const char*>(h + 12), 4) != "IHDR") {
      throw InputError("corrupt PNG header (no IHDR): " + name);
    }
    return cv::Size(static_cast<int>(std::min<uint32_t>(BigEndian(h + 16, 4), 1u << 30)),
                    static_cast<int>(std::min<uint32_t>(BigEndian(h + 20, 4), 1u << 30)));
  }
  if (got >= 3 && h[0] == 0xFF && h[1] == 0xD8 && h[2] == 0xFF) return JpegSize(in, name);
  if (got >= 2 && h[0] == 'B' && h[1] == 'M') {
    if (got < 26) throw InputError("corrupt BMP header: " + name);
    // The height is signed (negative = top-down rows).
    const int32_t height = static_cast<int32_t>(LittleEndian(h + 22, 4));
    const uint32_t width = LittleEndian(h + 18, 4);
    return cv::Size(static_cast<int>(std::min<uint32_t>(width, 1u << 30)),
                    height == INT32_MIN ? (1 << 30) : std::min(std::abs(height), 1 << 30));
  }
  if (got >= 2 && h[0] == 'P' && h[1] >= '1' && h[1] <= '6') return PnmSize(in, name);
  return std::nullopt;
}

cv::Mat ReadImage(const std::filesystem::path& path, int flags) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError("image file not found: " + path.string());
  if (std::filesystem::is_directory(path, ec)) throw InputError("expected an image file, got a directory: " + path.string());
  if (!cv::haveImageReader(path.string())) {
    throw InputError("not a readable image (unknown or corrupt format): " + path.string());
  }
  if (const std::optional<cv::Size> size = ImageHeaderSize(path)) {
    if (size->width < 1 || size->height < 1 || size->width > kMaxImageSide || size->height > kMaxImageSide) {
      throw InputError("image header declares " + std::to_string(size->width) + "x" + std::to_string(size->height) +
                       " pixels, outside 1.." + std::to_string(kMaxImageSide) + " per side: " + path.string());
    }
  }
  try {
    cv::Mat image = cv::imread(path.string(), flags);
    if (image.empty()) throw InputError("could not decode image (corrupt or empty): " + path.string());
    return image;
  } catch (const cv::Exception& e) {
    // e.err is OpenCV's one-line reason, without its source location.
    throw InputError("could not decode image (" + e.err + "): " + path.string());
  }
}

cv::Mat LoadGray8(const std::filesystem::path& path) {
  // IMREAD_UNCHANGED so that a 16-bit file is seen as such and refused, not silently scaled to 8 bits.
  cv::Mat raw = ReadImage(path, cv::IMREAD_UNCHANGED);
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

void WriteImageFile(const std::filesystem::path& path, const cv::Mat& image) {
  if (!cv::haveImageWriter(path.string())) {
    throw InputError("cannot write an image with this extension (use .png or .jpg): " + path.string());
  }
  // Encoded in memory, so that the bytes reach the disk through a checked stream (an encoder writing a file
  // itself may not report a full disk).
  std::vector<uchar> bytes;
  try {
    if (!cv::imencode(path.extension().string(), image, bytes)) throw InputError("could not encode image " + path.string());
  } catch (const cv::Exception& e) {
    throw InputError("could not write image " + path.string() + ": " + e.err);
  }
  WriteFileAtomically(path, [&](std::ostream& out) {
    out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  });
}

}  // namespace covis
