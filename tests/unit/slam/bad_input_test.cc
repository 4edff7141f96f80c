// What the pipeline says about input it cannot use: each case a clear InputError, or a reported tracking loss.
#include <fstream>
#include <random>
#include <sstream>

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "sw/slam/rgbd_images.h"
#include "sw/slam/run.h"
#include "tests/unit/slam/slam_test_support.h"

namespace covis::slam {
namespace {
namespace fs = std::filesystem;
using test::FreshDir;
using test::WriteImage;
using test::WriteText;

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

RgbdEntry Entry(const fs::path& color, const fs::path& depth) {
  RgbdEntry e;
  e.color = color;
  e.depth = depth;
  e.origin = "associations.txt:1";
  return e;
}

cv::Mat Color() { return cv::Mat(480, 640, CV_8UC3, cv::Scalar(90, 120, 150)); }
cv::Mat Depth16() { return cv::Mat(480, 640, CV_16UC1, cv::Scalar(10000)); }

TEST(BadInput, DepthOfTheWrongTypeIsRefusedWithWhatWasFound) {
  const fs::path d = FreshDir("types");
  WriteImage(d / "c.png", Color());
  WriteImage(d / "d8.png", cv::Mat(480, 640, CV_8UC1, cv::Scalar(40)));
  WriteImage(d / "d32.tiff", cv::Mat(480, 640, CV_32FC1, cv::Scalar(2.0f)));
  WriteImage(d / "d3.png", cv::Mat(480, 640, CV_16UC3, cv::Scalar(1000, 1000, 1000)));
  const RgbdCamera camera;
  const std::string eight = MessageOf([&] { LoadRgbdImages(Entry(d / "c.png", d / "d8.png"), camera); });
  EXPECT_NE(eight.find("depth image is 8-bit; expected 16-bit unsigned"), std::string::npos) << eight;
  EXPECT_NE(eight.find("associations.txt:1"), std::string::npos) << eight;
  const std::string metres = MessageOf([&] { LoadRgbdImages(Entry(d / "c.png", d / "d32.tiff"), camera); });
  EXPECT_NE(metres.find("32-bit float (metres?)"), std::string::npos) << metres;
  const std::string channels = MessageOf([&] { LoadRgbdImages(Entry(d / "c.png", d / "d3.png"), camera); });
  EXPECT_NE(channels.find("3 channels"), std::string::npos) << channels;
  const std::string missing = MessageOf([&] { LoadRgbdImages(Entry(d / "c.png", d / "none.png"), camera); });
  EXPECT_NE(missing.find("cannot read depth image"), std::string::npos) << missing;
  const std::string not_image = MessageOf([&] {
    WriteText(d / "text.png", "not an image");
    LoadRgbdImages(Entry(d / "text.png", d / "d8.png"), camera);
  });
  EXPECT_NE(not_image.find("cannot read colour image"), std::string::npos) << not_image;
}

TEST(BadInput, ColourAndDepthOfDifferentSizesAreRefusedWithBothSizes) {
  const RgbdCamera camera;
  const std::string m = MessageOf([&] { MakeRgbdImages(Color(), cv::Mat(240, 320, CV_16UC1, cv::Scalar(5000)), camera, "frame 3"); });
  EXPECT_NE(m.find("frame 3: colour 640x480 and depth 320x240 do not match"), std::string::npos) << m;
  // Sizes the intrinsics declare are accepted, even when they differ between the cameras.
  RgbdCamera declared = camera;
  declared.depth = ParseIntrinsics("292.5,292.5,160,120,320,240", "--depth-intrinsics");
  EXPECT_NO_THROW(MakeRgbdImages(Color(), cv::Mat(240, 320, CV_16UC1, cv::Scalar(5000)), declared, "frame 3"));
  EXPECT_NE(MessageOf([&] { MakeRgbdImages(cv::Mat(480, 640, CV_16UC3), Depth16(), camera, "f"); }).find("expected 8-bit"),
            std::string::npos);
}

// A textureless view (a white wall): no keypoints, so nothing to register against.
fs::path WhiteWall(int frames, double gap_after_second = 0) {
  const fs::path d = FreshDir("wall");
  std::string list;
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0, 2);
  for (int i = 0; i < frames; ++i) {
    cv::Mat depth = Depth16();  // 2 m at scale 5000, with sensor noise so no two frames are identical
    for (int v = 0; v < depth.rows; ++v) {
      for (int u = 0; u < depth.cols; ++u) depth.at<uint16_t>(v, u) = static_cast<uint16_t>(10000 + std::lround(noise(rng)));
    }
    const std::string n = std::to_string(i);
    WriteImage(d / "rgb" / (n + ".png"), cv::Mat(480, 640, CV_8UC3, cv::Scalar::all(250 - i)));
    WriteImage(d / "depth" / (n + ".png"), depth);
    const std::string stamp = std::to_string(i / 30.0 + (i >= 2 ? gap_after_second : 0.0));
    list += stamp + " rgb/" + n + ".png " + stamp + " depth/" + n + ".png\n";
  }
  WriteText(d / "associations.txt", list);
  return d;
}

TEST(BadInput, AWhiteWallIsReportedAsTrackingLossAndEveryFrameStillHasAPose) {
  RunOptions o;
  o.data = WhiteWall(3);
  o.slam.front_end.accel.backend = accel::Backend::kOff;
  const RunReport r = RunSlam(o);
  EXPECT_EQ(r.frames, 3);
  EXPECT_EQ(r.lost, 2);
  EXPECT_EQ(r.lost_frames, (std::vector<int>{1, 2}));
  EXPECT_EQ(r.trajectory.size(), 3u);
  const std::string text = FormatReport(r);
  EXPECT_NE(text.find("tracking lost on frames 1 2"), std::string::npos) << text;
}

TEST(BadInput, AGapInTheListIsReportedWithItsFrames) {
  RunOptions o;
  o.data = WhiteWall(4, 1.0);
  o.slam.front_end.accel.backend = accel::Backend::kOff;
  const RunReport r = RunSlam(o);
  ASSERT_EQ(r.notes.size(), 1u);
  const std::string text = FormatReport(r);
  EXPECT_NE(text.find("note: time gap between frames 1 -> 2 (associations.txt:3): 1.033 s (median step 0.033 s)"),
            std::string::npos) << text;
}

TEST(BadInput, RefusesAFullOutputFolderBeforeReadingAnyImage) {
  RunOptions o;
  o.data = WhiteWall(2);
  o.out = FreshDir("full_out");
  WriteText(o.out / "report.txt", "x");
  const std::string m = MessageOf([&] { RunSlam(o); });
  EXPECT_NE(m.find("is not empty; pass --force"), std::string::npos) << m;
  o.data = o.out / "nowhere";
  o.force = true;
  EXPECT_NE(MessageOf([&] { RunSlam(o); }).find("is not a folder"), std::string::npos);
  EXPECT_EQ(ReadText(o.out / "report.txt"), "x");
}

TEST(BadInput, ForceRefusesAnOutputFolderHoldingTheUsersFiles) {
  RunOptions o;
  o.data = WhiteWall(2);
  o.out = FreshDir("user_out");
  WriteText(o.out / "old.txt", "x");
  o.force = true;
  const std::string m = MessageOf([&] { RunSlam(o); });
  EXPECT_NE(m.find("holds 'old.txt', which covis did not write there"), std::string::npos) << m;
}

}  // namespace
}  // namespace covis::slam
