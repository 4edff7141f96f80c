#include "sw/core/real_images.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>

#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

namespace fs = std::filesystem;

class FakeDataDir : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("covis_real_images_" + std::to_string(::getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  void Touch(const std::string& relative) {
    fs::create_directories((root_ / relative).parent_path());
    std::ofstream(root_ / relative) << "x";
  }
  std::vector<std::string> Names(const std::vector<NamedImage>& images) {
    std::vector<std::string> names;
    for (const auto& i : images) names.push_back(i.name);
    return names;
  }
  fs::path root_;
};

TEST_F(FakeDataDir, ListsWhatExistsInTheFixedOrder) {
  Touch("rgbd-pair/2.png");
  Touch("kitti07-mini/image_0/000080.png");
  Touch("kitti07-mini/image_0/000000.png");
  Touch("kitti07-mini/image_0/000001.png");
  Touch("opencv-box/box.png");
  Touch("oxford-graf/graf2.png");
  const auto images = RealImages(root_, 2);  // every 80th frame
  EXPECT_EQ(Names(images), (std::vector<std::string>{"graf2", "box", "kitti07/000000", "kitti07/000080", "rgbd/2"}));
  EXPECT_EQ(images.front().path, root_ / "oxford-graf/graf2.png");
  EXPECT_EQ(Names(RealImages(root_)),
            (std::vector<std::string>{"graf2", "box", "kitti07/000000", "kitti07/000001", "kitti07/000080", "rgbd/2"}));
  EXPECT_EQ(Names(RealImages(root_, 0)), (std::vector<std::string>{"graf2", "box", "rgbd/2"}));
}

TEST_F(FakeDataDir, KittiCountsFramesThatExist) {
  Touch("kitti07-mini/image_0/000080.png");
  EXPECT_EQ(Names(RealKittiFrames(root_, 2)), (std::vector<std::string>{"kitti07/000080"}));
  EXPECT_TRUE(RealKittiFrames(root_, 0).empty());
  EXPECT_TRUE(RealImages(root_ / "missing").empty());
}

TEST(RealImages, TheSharedDataSetHasAllOfThem) {
  const auto images = RealImages(DataDir());
  COVIS_REQUIRE_DATA(images);
  EXPECT_EQ(images.size(), 6u + 2u + 160u + 2u);
}

}  // namespace
}  // namespace covis
