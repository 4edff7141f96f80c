#pragma once
// The real images of the data set (../shared/data, docs in its README) that the kernel checks sweep, in one fixed
// order: graf1-6, box, box_in_scene, KITTI 07 frames, the RGB-D pair's colour frames. The unit and cosim tests
// (tests/support/test_data.h) and `covis cosim fast|orb` list them from here, so all of them mean the same set.

#include <filesystem>
#include <string>
#include <vector>

namespace covis {

// A real image of the data set by a short name.
struct NamedImage {
  std::string name;  // e.g. "graf1", "kitti07/000042", "rgbd/1"
  std::filesystem::path path;
};

// The images above that exist under `data_dir`, with `kitti_frames` KITTI frames evenly spaced over the 160 of the
// sequence (all 160 by default, none for 0).
std::vector<NamedImage> RealImages(const std::filesystem::path& data_dir, int kitti_frames = 160);

// Only the KITTI part: the first `count` frames of that even spacing that exist under `data_dir`.
std::vector<NamedImage> RealKittiFrames(const std::filesystem::path& data_dir, int count);

}  // namespace covis
