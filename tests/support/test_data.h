#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "sw/core/real_images.h"

namespace covis::test {

// A real image of ../shared/data (or $COVIS_DATA_DIR) by a short name (sw/core/real_images.h).
using NamedImage = ::covis::NamedImage;

// Every grey-convertible 8-bit image of the real data set the kernels are checked on: graf1–6, box,
// box_in_scene, the 160 KITTI frames and the RGB-D pair's colour frames. Empty when the data is missing.
std::vector<NamedImage> AllRealImages();

// A subset: the first `count` KITTI frames, evenly spaced over the sequence.
std::vector<NamedImage> KittiFrames(int count);

// The grey image, or an empty Mat when it cannot be read (callers skip then).
cv::Mat LoadGrayOrEmpty(const std::filesystem::path& path);

}  // namespace covis::test

// Skips the current test with a message when the real data is not there (never a silent pass).
#define COVIS_REQUIRE_DATA(images)                                                          \
  do {                                                                                      \
    if ((images).empty()) GTEST_SKIP() << "real data not found under " << covis::DataDir(); \
  } while (0)
