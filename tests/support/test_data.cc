#include "tests/support/test_data.h"

#include "sw/core/data_dir.h"
#include "sw/core/image_io.h"

namespace covis::test {

std::vector<NamedImage> AllRealImages() { return RealImages(DataDir()); }

std::vector<NamedImage> KittiFrames(int count) { return RealKittiFrames(DataDir(), count); }

cv::Mat LoadGrayOrEmpty(const std::filesystem::path& path) {
  try {
    return LoadGray8(path);
  } catch (const std::exception&) {
    return cv::Mat();
  }
}

}  // namespace covis::test
