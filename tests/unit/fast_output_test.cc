#include "sw/fast/fast_output.h"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "sw/core/error.h"

namespace covis {
namespace {

std::filesystem::path TempDir() {
  auto dir = std::filesystem::temp_directory_path() / ("covis_fast_output_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

TEST(FastOutputTest, CsvHasHeaderAndOneLinePerCorner) {
  std::ostringstream out;
  WriteCornersCsv({{3, 4, 5}, {100, 7, 255}}, out);
  EXPECT_EQ(out.str(), "x,y,score\n3,4,5\n100,7,255\n");
  std::ostringstream empty;
  WriteCornersCsv({}, empty);
  EXPECT_EQ(empty.str(), "x,y,score\n");
}

TEST(FastOutputTest, RefusesToOverwriteWithoutForce) {
  const auto dir = TempDir();
  const auto file = dir / "exists.csv";
  std::ofstream(file) << "old";
  EXPECT_THROW(CheckOutputPath(file, false), InputError);
  EXPECT_NO_THROW(CheckOutputPath(file, true));
  EXPECT_NO_THROW(CheckOutputPath(dir / "new.csv", false));
  EXPECT_THROW(CheckOutputPath(dir, true), InputError);                         // a directory
  EXPECT_THROW(CheckOutputPath(dir / "no_such_dir" / "x.csv", true), InputError);  // missing folder
  try {
    CheckOutputPath(file, false);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--force"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

TEST(FastOutputTest, OverlayMarksCornersInColour) {
  cv::Mat gray(40, 40, CV_8UC1, cv::Scalar(100));
  const cv::Mat overlay = DrawCornerOverlay(gray, {{20, 20, 200}});
  ASSERT_EQ(overlay.type(), CV_8UC3);
  ASSERT_EQ(overlay.size(), gray.size());
  // The circle of radius 3 passes through (23, 20); a strong corner is drawn red, the centre is untouched.
  EXPECT_EQ(overlay.at<cv::Vec3b>(20, 23), cv::Vec3b(0, 64, 255));
  EXPECT_EQ(overlay.at<cv::Vec3b>(20, 20), cv::Vec3b(100, 100, 100));
  EXPECT_EQ(overlay.at<cv::Vec3b>(5, 5), cv::Vec3b(100, 100, 100));
}

TEST(FastOutputTest, WriteImageChecksExtensionAndWrites) {
  const auto dir = TempDir();
  cv::Mat img(8, 8, CV_8UC3, cv::Scalar(1, 2, 3));
  EXPECT_THROW(WriteImage(img, dir / "overlay.notanimage"), InputError);
  WriteImage(img, dir / "overlay.png");
  const cv::Mat back = cv::imread((dir / "overlay.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
  std::filesystem::remove_all(dir);
}

TEST(FastOutputTest, CsvFileWriteFailsClearly) {
  EXPECT_THROW(WriteCornersCsv({}, std::filesystem::path("/nonexistent_dir_covis/x.csv")), InputError);
}

}  // namespace
}  // namespace covis
