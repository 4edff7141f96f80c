// HLS C-simulation of fast_accel against the golden model: bit-exact corners, scores and order.
#include "hls/fast/fast_accel.h"

#include <string>

#include <gtest/gtest.h>

#include "sim/fast/fast_csim.h"
#include "sim/fast/fast_frame.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/fast/fast9.h"
#include "sw/fast/fast_accel_engine.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

using sim::FastAccelResult;
using sim::PackFrame;
using sim::RunFastAccelCsimRaw;

std::vector<FastCorner> HlsCorners(const cv::Mat& gray, uint32_t threshold) {
  return ToFastCorners(sim::RunFastAccelCsim(gray, threshold).corners);
}

void ExpectEqualsGolden(const cv::Mat& gray, int threshold, const std::string& what) {
  const FastAccelResult hls = sim::RunFastAccelCsim(gray, static_cast<uint32_t>(threshold));
  const std::vector<FastCorner> hls_corners = ToFastCorners(hls.corners);
  const std::vector<FastCorner> golden = DetectFast9(gray, {threshold});
  const std::string ctx = what + " t=" + std::to_string(threshold);
  EXPECT_EQ(hls.status, 0u) << ctx;
  EXPECT_TRUE(hls.terminated) << ctx << ": " << hls.stream_error;
  EXPECT_EQ(hls.pixels_consumed, gray.total()) << ctx;
  EXPECT_EQ(hls.corner_count, hls.corners.size()) << ctx;
  ASSERT_EQ(hls_corners.size(), golden.size()) << ctx;
  // Element-wise: same corners, same scores, same (raster) order.
  for (size_t i = 0; i < golden.size(); ++i) {
    ASSERT_EQ(hls_corners[i], golden[i]) << ctx << " corner " << i << ": hls (" << hls_corners[i].x << ","
                                         << hls_corners[i].y << "," << int(hls_corners[i].score) << ") golden ("
                                         << golden[i].x << "," << golden[i].y << "," << int(golden[i].score) << ")";
  }
}

// KITTI frames (160 of them, 1226x370) run at t = 20 only, to keep the suite within seconds; every other real
// image (graf1-6, box, box_in_scene, rgbd 1-2) runs at t = 7, 20 and 40.
TEST(FastAccelTest, EqualsGoldenOnAllRealImages) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  int kitti = 0;
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    ASSERT_FALSE(gray.empty()) << image.path;
    if (image.name.rfind("kitti07/", 0) == 0) {
      ++kitti;
      ExpectEqualsGolden(gray, 20, image.name);
    } else {
      for (int t : {7, 20, 40}) ExpectEqualsGolden(gray, t, image.name);
    }
    if (HasFatalFailure()) return;
  }
  EXPECT_EQ(kitti, 160);
}

TEST(FastAccelTest, EqualsGoldenOnEdgeCases) {
  cv::RNG rng(12345);
  cv::Mat flat(64, 64, CV_8UC1, cv::Scalar(128));
  ExpectEqualsGolden(flat, 0, "flat");
  EXPECT_TRUE(sim::RunFastAccelCsim(flat, 0).corners.empty());

  cv::Mat checker(64, 80, CV_8UC1);
  for (int y = 0; y < checker.rows; ++y)
    for (int x = 0; x < checker.cols; ++x) checker.at<uint8_t>(y, x) = ((x / 4 + y / 4) % 2) ? 230 : 20;
  for (int t : {0, 7, 20, 40, 255}) ExpectEqualsGolden(checker, t, "checkerboard");

  cv::Mat noise(120, 160, CV_8UC1);
  rng.fill(noise, cv::RNG::UNIFORM, 0, 256);
  for (int t : {0, 7, 20, 40, 128, 254, 255}) ExpectEqualsGolden(noise, t, "noise");

  for (int size : {7, 8, 9, 13}) {
    cv::Mat small(size, size, CV_8UC1);
    rng.fill(small, cv::RNG::UNIFORM, 0, 256);
    for (int t : {0, 7, 20}) ExpectEqualsGolden(small, t, "small " + std::to_string(size));
  }
  for (int width = 1; width <= 6; ++width) {
    cv::Mat narrow(50, width, CV_8UC1);
    rng.fill(narrow, cv::RNG::UNIFORM, 0, 256);
    ExpectEqualsGolden(narrow, 0, "width " + std::to_string(width));
    cv::Mat flat_narrow(width, 50, CV_8UC1);
    rng.fill(flat_narrow, cv::RNG::UNIFORM, 0, 256);
    ExpectEqualsGolden(flat_narrow, 0, "height " + std::to_string(width));
  }
  for (auto [w, h] : {std::pair{33, 17}, {101, 7}, {7, 99}, {255, 129}}) {
    cv::Mat odd(h, w, CV_8UC1);
    rng.fill(odd, cv::RNG::UNIFORM, 0, 256);
    for (int t : {0, 20}) ExpectEqualsGolden(odd, t, "odd " + std::to_string(w) + "x" + std::to_string(h));
  }
  // The widest line the line buffers hold, and a noise image whose corners touch every border row/column.
  cv::Mat widest(9, static_cast<int>(kFastMaxWidth), CV_8UC1);
  rng.fill(widest, cv::RNG::UNIFORM, 0, 256);
  ExpectEqualsGolden(widest, 10, "max width");
}

// Line buffers are not cleared between frames in hardware; a frame must not see the previous one.
TEST(FastAccelTest, BackToBackFramesAreIndependent) {
  cv::RNG rng(99);
  cv::Mat a(40, 60, CV_8UC1), b(40, 60, CV_8UC1);
  rng.fill(a, cv::RNG::UNIFORM, 0, 256);
  rng.fill(b, cv::RNG::UNIFORM, 0, 256);
  EXPECT_EQ(HlsCorners(b, 5), DetectFast9(b, {5}));
  EXPECT_EQ(HlsCorners(a, 5), DetectFast9(a, {5}));
}

TEST(FastAccelTest, BadParametersSetStatusAndOnlyTerminate) {
  cv::Mat img(16, 16, CV_8UC1, cv::Scalar(3));
  const auto beats = PackFrame(img);
  struct Case {
    uint32_t w, h, t, status;
  };
  for (const Case& c : {Case{0, 16, 20, kFastStatusBadWidth}, Case{kFastMaxWidth + 1, 16, 20, kFastStatusBadWidth},
                        Case{16, 0, 20, kFastStatusBadHeight}, Case{16, kFastMaxHeight + 1, 20, kFastStatusBadHeight},
                        Case{16, 16, 256, kFastStatusBadThreshold}, Case{16, 16, 0xFFFFFFFFu, kFastStatusBadThreshold},
                        Case{0, 0, 300, kFastStatusBadWidth | kFastStatusBadHeight | kFastStatusBadThreshold}}) {
    const auto r = RunFastAccelCsimRaw(beats, c.w, c.h, c.t);
    const std::string ctx = std::to_string(c.w) + "x" + std::to_string(c.h) + " t=" + std::to_string(c.t);
    EXPECT_EQ(r.status, c.status) << ctx;
    EXPECT_TRUE(r.terminated) << ctx << ": " << r.stream_error;
    EXPECT_TRUE(r.corners.empty()) << ctx;
    EXPECT_EQ(r.corner_count, 0u) << ctx;
    EXPECT_EQ(r.pixels_consumed, 0u) << ctx;
  }
  // Threshold 255 is legal.
  EXPECT_EQ(RunFastAccelCsimRaw(beats, 16, 16, 255).status, 0u);
}

TEST(FastAccelTest, FramingErrorsAreFlaggedAndFrameStillConsumed) {
  cv::RNG rng(5);
  cv::Mat img(30, 40, CV_8UC1);
  rng.fill(img, cv::RNG::UNIFORM, 0, 256);
  const auto good = PackFrame(img);
  const auto golden = DetectFast9(img, {10});
  ASSERT_EQ(RunFastAccelCsimRaw(good, 40, 30, 10).status, 0u);

  auto check = [&](std::vector<drivers::FastPixel> beats, const char* what) {
    beats.push_back(good[0]);  // one extra beat must stay in the stream: exactly width*height are read
    const auto r = RunFastAccelCsimRaw(beats, 40, 30, 10);
    EXPECT_EQ(r.status, kFastStatusFraming) << what;
    EXPECT_EQ(r.pixels_consumed, good.size()) << what;
    EXPECT_TRUE(r.terminated) << what << ": " << r.stream_error;
    EXPECT_EQ(ToFastCorners(r.corners), golden) << what << ": the pixel data itself was fine";
  };
  auto no_sof = good;
  no_sof[0].user = false;
  check(no_sof, "missing TUSER on the first pixel");
  auto extra_sof = good;
  extra_sof[41].user = true;
  check(extra_sof, "TUSER on a later pixel");
  auto early_eol = good;
  early_eol[38].last = true;
  check(early_eol, "TLAST before the line end");
  auto missing_eol = good;
  missing_eol[79].last = false;
  check(missing_eol, "TLAST missing at a line end");
}

// A frame given as a wider/narrower raster than its beats: the kernel trusts the registers.
TEST(FastAccelTest, WrongWidthRegisterIsAFramingError) {
  cv::Mat img(20, 20, CV_8UC1, cv::Scalar(7));
  auto beats = PackFrame(img);
  const auto r = RunFastAccelCsimRaw(beats, 25, 16, 20);  // 400 pixels either way, lines of 25 vs 20
  EXPECT_EQ(r.status, kFastStatusFraming);
  EXPECT_EQ(r.pixels_consumed, 400u);
  EXPECT_TRUE(r.terminated);
}

}  // namespace
}  // namespace covis
