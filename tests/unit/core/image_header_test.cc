#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis {
namespace {

namespace fs = std::filesystem;

fs::path Write(const std::string& name, const std::vector<uchar>& bytes) {
  const fs::path p = fs::temp_directory_path() / ("covis_header_" + std::to_string(::getpid()) + name);
  std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  return p;
}

std::vector<uchar> Encode(const std::string& ext) {
  std::vector<uchar> bytes;
  cv::imencode(ext, cv::Mat(24, 40, CV_8UC1, cv::Scalar(90)), bytes);
  return bytes;
}

void PutBigEndian(std::vector<uchar>& b, size_t at, uint32_t v, int n) {
  for (int i = n - 1; i >= 0; --i, v >>= 8) b[at + i] = static_cast<uchar>(v & 0xFF);
}

void PutLittleEndian(std::vector<uchar>& b, size_t at, uint32_t v) {
  for (int i = 0; i < 4; ++i, v >>= 8) b[at + i] = static_cast<uchar>(v & 0xFF);
}

// PNG's chunk CRC (ISO 3309), so that the patched header is a valid one and reaches OpenCV's size check.
uint32_t Crc32(const uchar* data, size_t n) {
  uint32_t crc = 0xFFFFFFFFu;
  for (size_t i = 0; i < n; ++i) {
    crc ^= data[i];
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

// Each format written by OpenCV, then its header patched to claim 40000x40000 (OpenCV's decoder would hit its
// CV_IO_MAX_IMAGE_PIXELS assertion or allocate 1.6 GB).
std::vector<std::pair<std::string, std::vector<uchar>>> Huge() {
  std::vector<uchar> png = Encode(".png");
  PutBigEndian(png, 16, 40000, 4);
  PutBigEndian(png, 20, 40000, 4);
  PutBigEndian(png, 29, Crc32(png.data() + 12, 17), 4);  // over "IHDR" and its 13 data bytes
  std::vector<uchar> jpg = Encode(".jpg");
  for (size_t i = 2; i + 8 < jpg.size(); ++i) {
    if (jpg[i] == 0xFF && jpg[i + 1] == 0xC0) {
      PutBigEndian(jpg, i + 5, 40000, 2);
      PutBigEndian(jpg, i + 7, 40000, 2);
      break;
    }
  }
  std::vector<uchar> bmp = Encode(".bmp");
  PutLittleEndian(bmp, 18, 40000);
  PutLittleEndian(bmp, 22, 40000);
  const std::string pgm_header = "P5\n# comment\n40000 40000\n255\n";
  std::vector<uchar> pgm(pgm_header.begin(), pgm_header.end());
  pgm.resize(pgm.size() + 16, 7);
  return {{".png", png}, {".jpg", jpg}, {".bmp", bmp}, {".pgm", pgm}};
}

TEST(ImageHeaderTest, RealImagesReportTheirSize) {
  for (const char* ext : {".png", ".jpg", ".bmp", ".pgm"}) {
    const fs::path p = Write(std::string("ok") + ext, Encode(ext));
    const std::optional<cv::Size> size = ImageHeaderSize(p);
    ASSERT_TRUE(size.has_value()) << ext;
    EXPECT_EQ(*size, cv::Size(40, 24)) << ext;
    EXPECT_EQ(LoadGray8(p).size(), cv::Size(40, 24)) << ext;
    fs::remove(p);
  }
}

TEST(ImageHeaderTest, HugeHeaderIsRefusedBeforeDecoding) {
  for (const auto& [ext, bytes] : Huge()) {
    const fs::path p = Write("huge" + ext, bytes);
    try {
      LoadGray8(p);
      ADD_FAILURE() << ext << ": no error";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("header declares 40000x40000"), std::string::npos) << ext << ": " << e.what();
    }
    EXPECT_THROW(ReadImage(p, cv::IMREAD_UNCHANGED), InputError) << ext;
    fs::remove(p);
  }
}

TEST(ImageHeaderTest, TruncatedHeaderIsAnInputError) {
  std::vector<uchar> png = Encode(".png");
  png.resize(12);
  const fs::path p = Write("short.png", png);
  EXPECT_THROW(LoadGray8(p), InputError);
  fs::remove(p);
}

}  // namespace
}  // namespace covis
