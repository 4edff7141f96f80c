#pragma once

#include <filesystem>
#include <optional>

#include <opencv2/core.hpp>

namespace covis {

// Largest image side the software accepts; beyond it a request is refused rather than allocating gigabytes.
inline constexpr int kMaxImageSide = 16384;

// The pixel size a PNG, JPEG, BMP or PNM (PGM/PPM) file's header declares, read without decoding; nullopt for
// another format (the decoder then checks). Throws InputError for a header that cannot be read.
std::optional<cv::Size> ImageHeaderSize(const std::filesystem::path& path);

// cv::imread with the checks first: the file exists and is an image, its header declares no side larger than
// kMaxImageSide (OpenCV's own limit is an assertion), and a decoder failure is an InputError naming the file.
cv::Mat ReadImage(const std::filesystem::path& path, int flags);

// Loads an 8-bit image as single-channel grey (colour is converted with OpenCV's BGR2GRAY, as cv::ORB does).
// Throws InputError naming the file for: a missing file, a file that is not an image, an image with more than
// 8 bits per sample (e.g. 16-bit depth PNGs), an empty image, or a side larger than kMaxImageSide.
cv::Mat LoadGray8(const std::filesystem::path& path);

// Checks that an in-memory image is a non-empty CV_8UC1 Mat no larger than kMaxImageSide; throws InputError
// otherwise. `what` names the image in the message.
void CheckGray8(const cv::Mat& image, const char* what);

// Writes `image` to `path` in the format its extension names, complete or not at all (sw/core/atomic_file.h).
// Throws InputError naming the file for an extension no encoder takes, an encoder error or a failed write.
void WriteImageFile(const std::filesystem::path& path, const cv::Mat& image);

}  // namespace covis
