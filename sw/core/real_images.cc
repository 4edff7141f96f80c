#include "sw/core/real_images.h"

#include <algorithm>
#include <cstdio>
#include <system_error>

namespace covis {
namespace {

void AddIfExists(std::vector<NamedImage>* out, const std::filesystem::path& dir, const std::string& name,
                 const std::string& relative) {
  std::filesystem::path path = dir / relative;
  std::error_code ec;
  if (std::filesystem::exists(path, ec)) out->push_back({name, std::move(path)});
}

std::string KittiName(int frame) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%06d", frame);
  return buf;
}

constexpr int kKittiFrames = 160;  // kitti07-mini

}  // namespace

std::vector<NamedImage> RealKittiFrames(const std::filesystem::path& data_dir, int count) {
  std::vector<NamedImage> frames;
  if (count <= 0) return frames;
  const int step = std::max(1, kKittiFrames / count);
  for (int f = 0; f < kKittiFrames && static_cast<int>(frames.size()) < count; f += step) {
    AddIfExists(&frames, data_dir, "kitti07/" + KittiName(f), "kitti07-mini/image_0/" + KittiName(f) + ".png");
  }
  return frames;
}

std::vector<NamedImage> RealImages(const std::filesystem::path& data_dir, int kitti_frames) {
  std::vector<NamedImage> images;
  for (int i = 1; i <= 6; ++i) {
    AddIfExists(&images, data_dir, "graf" + std::to_string(i), "oxford-graf/graf" + std::to_string(i) + ".png");
  }
  AddIfExists(&images, data_dir, "box", "opencv-box/box.png");
  AddIfExists(&images, data_dir, "box_in_scene", "opencv-box/box_in_scene.png");
  for (auto& frame : RealKittiFrames(data_dir, kitti_frames)) images.push_back(std::move(frame));
  AddIfExists(&images, data_dir, "rgbd/1", "rgbd-pair/1.png");
  AddIfExists(&images, data_dir, "rgbd/2", "rgbd-pair/2.png");
  return images;
}

}  // namespace covis
