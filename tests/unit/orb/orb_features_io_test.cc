#include "sw/orb/orb_features_io.h"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include <opencv2/imgproc.hpp>

#include "sw/orb/orb.h"

namespace covis {
namespace {

TEST(OrbFeaturesIoTest, RoundTripThroughOpenCvReaderAndNoSilentOverwrite) {
  cv::Mat image(240, 320, CV_8UC1);
  cv::randu(image, 0, 256);
  cv::GaussianBlur(image, image, cv::Size(5, 5), 1.5);
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  Orb::create(300)->detectAndCompute(image, cv::noArray(), kps, desc);
  ASSERT_FALSE(kps.empty());
  const auto dir = std::filesystem::temp_directory_path() / ("covis_orb_io_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (const char* name : {"f.yml.gz", "f.xml", "f.json"}) {
    const auto path = dir / name;
    std::filesystem::remove(path);
    WriteOrbFeatures(path, kps, desc, false);
    // OpenCV's own reader, no covis code.
    cv::FileStorage fs(path.string(), cv::FileStorage::READ);
    ASSERT_TRUE(fs.isOpened()) << name;
    std::vector<cv::KeyPoint> k2;
    cv::Mat d2;
    cv::read(fs["keypoints"], k2);
    fs["descriptors"] >> d2;
    ASSERT_EQ(k2.size(), kps.size()) << name;
    for (size_t i = 0; i < kps.size(); ++i) {
      EXPECT_EQ(k2[i].pt, kps[i].pt);
      EXPECT_EQ(k2[i].octave, kps[i].octave);
      EXPECT_EQ(k2[i].angle, kps[i].angle);
    }
    EXPECT_EQ(cv::norm(d2, desc, cv::NORM_HAMMING), 0) << name;
    EXPECT_THROW(WriteOrbFeatures(path, kps, desc, false), InputError) << "must not overwrite";
    EXPECT_NO_THROW(WriteOrbFeatures(path, kps, desc, true));
    std::vector<cv::KeyPoint> k3;
    cv::Mat d3;
    ReadOrbFeatures(path, &k3, &d3);
    EXPECT_EQ(k3.size(), kps.size());
  }
  EXPECT_THROW(WriteOrbFeatures("/nonexistent_dir/x.yml", kps, desc, true), InputError);
  EXPECT_THROW(ReadOrbFeatures(dir / "missing.yml", &kps, &desc), InputError);
  std::filesystem::remove_all(dir);
}

// Found by fuzz_features: a descriptor matrix whose data does not fill rows x cols made cv::read throw
// cv::Exception, which is no InputError.
TEST(OrbFeaturesIoTest, MalformedMatrixIsAnInputError) {
  const auto path = std::filesystem::temp_directory_path() / ("covis_features_" + std::to_string(::getpid()) + ".yml");
  std::ofstream(path) << "%YAML:1.0\n---\nkeypoints: [ 1., 2., 31., 0., 0., 0, -1 ]\n"
                         "descriptors: !!opencv-matrix\n   rows: 2\n   cols: 4\n   dt: u\n   data: [ 1, 2, 3 ]\n";
  std::vector<cv::KeyPoint> keypoints;
  cv::Mat descriptors;
  EXPECT_THROW(ReadOrbFeatures(path, &keypoints, &descriptors), InputError);
  std::filesystem::remove(path);
  // A declared size the data does not hold is refused before OpenCV allocates it (here 2 GiB for 4 values).
  const auto json = std::filesystem::temp_directory_path() / ("covis_features_" + std::to_string(::getpid()) + ".json");
  std::ofstream(json) << R"({"keypoints": [1.0, 2.0, 31.0, 0.0, 0.0, 0, -1], "descriptors": {"type_id": "opencv-matrix", )"
                         R"("rows": 65536, "cols": 32768, "dt": "u", "data": [1, 2, 3, 4]}})";
  EXPECT_THROW(ReadOrbFeatures(json, &keypoints, &descriptors), InputError);
  std::filesystem::remove(json);
}

}  // namespace
}  // namespace covis
