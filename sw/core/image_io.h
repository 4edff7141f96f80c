#pragma once

#include <filesystem>

#include <opencv2/core.hpp>

namespace covis {

// Largest image side the software accepts; beyond it a request is refused rather than allocating gigabytes.
inline constexpr int kMaxImageSide = 16384;

// Loads an 8-bit image as single-channel grey (colour is converted with OpenCV's BGR2GRAY, as cv::ORB does).
// Throws InputError naming the file for: a missing file, a file that is not an image, an image with more than
// 8 bits per sample (e.g. 16-bit depth PNGs), an empty image, or a side larger than kMaxImageSide.
cv::Mat LoadGray8(const std::filesystem::path& path);

// Checks that an in-memory image is a non-empty CV_8UC1 Mat no larger than kMaxImageSide; throws InputError
// otherwise. `what` names the image in the message.
void CheckGray8(const cv::Mat& image, const char* what);

}  // namespace covis
