#include "tests/support/test_data.h"

#include <algorithm>
#include <cstdio>

#include "sw/core/data_dir.h"
#include "sw/core/image_io.h"

namespace covis::test {
namespace {

void AddIfExists(std::vector<NamedImage>* out, const std::string& name, const std::string& relative) {
  if (auto path = FindDataFile(relative)) out->push_back({name, *path});
}

std::string KittiName(int frame) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%06d", frame);
  return buf;
}

}  // namespace

std::vector<NamedImage> AllRealImages() {
  std::vector<NamedImage> images;
  for (int i = 1; i <= 6; ++i) {
    AddIfExists(&images, "graf" + std::to_string(i), "oxford-graf/graf" + std::to_string(i) + ".png");
  }
  AddIfExists(&images, "box", "opencv-box/box.png");
  AddIfExists(&images, "box_in_scene", "opencv-box/box_in_scene.png");
  for (int f = 0; f < 160; ++f) AddIfExists(&images, "kitti07/" + KittiName(f), "kitti07-mini/image_0/" + KittiName(f) + ".png");
  AddIfExists(&images, "rgbd/1", "rgbd-pair/1.png");
  AddIfExists(&images, "rgbd/2", "rgbd-pair/2.png");
  return images;
}

std::vector<NamedImage> KittiFrames(int count) {
  std::vector<NamedImage> frames;
  if (count <= 0) return frames;
  const int step = std::max(1, 160 / count);
  for (int f = 0; f < 160 && static_cast<int>(frames.size()) < count; f += step) {
    AddIfExists(&frames, "kitti07/" + KittiName(f), "kitti07-mini/image_0/" + KittiName(f) + ".png");
  }
  return frames;
}

cv::Mat LoadGrayOrEmpty(const std::filesystem::path& path) {
  try {
    return LoadGray8(path);
  } catch (const std::exception&) {
    return cv::Mat();
  }
}

}  // namespace covis::test
