// The whole frame through the accelerated schedule with both HLS kernels as C-simulation (ExtractOrbHls: the
// schedule of sw/orb/orb_accel_engine.h on sim::OrbCsimIps) against the golden model: bit-identical keypoints
// (level, x, y, FAST score, Harris, moments, angle bin) and descriptors.
// Default run: a subset at 500 and 1000 features; the full ORB image list (graf1-6, box, box_in_scene, 20 KITTI
// frames, the RGB-D pair) is the `slow` test hls_orb_frame_full_test.
#include "sw/cosim/orb_hls.h"

#include <cstdlib>
#include <string>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

bool FullRun() {
  const char* v = std::getenv("COVIS_HLS_ORB_FULL");
  return v != nullptr && std::string(v) == "1";
}

std::vector<test::NamedImage> FrameImages() {
  std::vector<test::NamedImage> out;
  const bool full = FullRun();
  for (const auto& image : test::AllRealImages()) {
    const bool kitti = image.name.rfind("kitti07/", 0) == 0;
    if (kitti) continue;
    if (full || image.name == "graf3" || image.name == "box_in_scene" || image.name == "rgbd/2") out.push_back(image);
  }
  const auto kitti = test::KittiFrames(full ? 20 : 1);
  out.insert(out.end(), kitti.begin(), kitti.end());
  return out;
}

void ExpectIdentical(const OrbFeatures& hls, const OrbFeatures& golden, const std::string& what) {
  ASSERT_EQ(hls.keypoints.size(), golden.keypoints.size()) << what;
  for (size_t i = 0; i < golden.keypoints.size(); ++i) ASSERT_EQ(hls.keypoints[i], golden.keypoints[i]) << what << " #" << i;
  ASSERT_EQ(hls.descriptors.rows, golden.descriptors.rows) << what;
  ASSERT_EQ(cv::norm(hls.descriptors, golden.descriptors, cv::NORM_HAMMING), 0) << what;
}

TEST(OrbCsimTest, WholeFrameEqualsGoldenOnRealImages) {
  const auto images = FrameImages();
  COVIS_REQUIRE_DATA(images);
  for (int nfeatures : {500, 1000}) {
    OrbOptions options;
    options.nfeatures = nfeatures;
    for (const auto& image : images) {
      const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
      const OrbHlsFrame frame = ExtractOrbHls(gray, cv::Mat(), options);
      ExpectIdentical(frame.features, ExtractOrbGolden(gray, cv::Mat(), options),
                      image.name + " n=" + std::to_string(nfeatures));
      uint64_t level = 0, harris = 0, describe = 0;
      for (const auto& s : frame.run.levels) {
        level += s.stream_cycles;
        harris += s.harris_cycles;
        describe += s.describe_cycles;
      }
      std::cout << "[ info ] " << image.name << " " << gray.cols << "x" << gray.rows << " n=" << nfeatures << ": "
                << frame.features.keypoints.size() << " keypoints; kernel loop counts: level passes " << level
                << ", Harris " << harris << ", describe " << describe << "\n";
    }
  }
  std::cout << "[ info ] " << images.size() << " images x 2 budgets: HLS C-sim == golden\n";
}

TEST(OrbCsimTest, MaskedFrameEqualsGolden) {
  std::vector<test::NamedImage> images;
  for (const auto& image : test::AllRealImages())
    if (image.name == "graf1") images.push_back(image);
  COVIS_REQUIRE_DATA(images);
  const cv::Mat gray = test::LoadGrayOrEmpty(images[0].path);
  cv::Mat mask(gray.size(), CV_8UC1, cv::Scalar(0));
  cv::rectangle(mask, cv::Rect(100, 80, 500, 400), cv::Scalar(255), cv::FILLED);
  OrbOptions options;
  options.nfeatures = 1000;
  ExpectIdentical(ExtractOrbHls(gray, mask, options).features, ExtractOrbGolden(gray, mask, options), "graf1 masked");
}

TEST(OrbCsimTest, FewerLevelsAndSmallImages) {
  cv::Mat img(150, 200, CV_8UC1);
  cv::randu(img, 0, 255);
  cv::GaussianBlur(img, img, cv::Size(5, 5), 1.5);
  for (int nlevels : {1, 3, 8}) {
    OrbOptions options;
    options.nlevels = nlevels;
    options.nfeatures = 300;
    options.fast_threshold = 5;
    const OrbHlsFrame frame = ExtractOrbHls(img, cv::Mat(), options);
    ExpectIdentical(frame.features, ExtractOrbGolden(img, cv::Mat(), options), "noise nlevels " + std::to_string(nlevels));
    EXPECT_FALSE(frame.features.keypoints.empty());
  }
}

TEST(OrbCsimTest, BadInput) {
  OrbOptions options;
  EXPECT_THROW(ExtractOrbHls(cv::Mat(), cv::Mat(), options), InputError);
  EXPECT_THROW(ExtractOrbHls(cv::Mat(100, 100, CV_16UC1), cv::Mat(), options), InputError);
  EXPECT_THROW(ExtractOrbHls(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)), cv::Mat(50, 50, CV_8UC1), options),
               InputError);
  options.nlevels = 0;
  EXPECT_THROW(ExtractOrbHls(cv::Mat(100, 100, CV_8UC1, cv::Scalar(0)), cv::Mat(), options), InputError);
  // Wider than the kernel's line buffers: the kernel refuses (bad_size), the wrapper says so.
  EXPECT_THROW(ExtractOrbHls(cv::Mat(80, 2100, CV_8UC1, cv::Scalar(0)), cv::Mat(), OrbOptions{}), DeviceError);
}

}  // namespace
}  // namespace covis
