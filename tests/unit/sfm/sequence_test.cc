#include "sw/sfm/sequence.h"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"

namespace covis::sfm {
namespace {
namespace fs = std::filesystem;

fs::path TempDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("covis_seq_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(Sequence, OpensKittiLayoutWithStampsCalibrationAndGroundTruth) {
  const auto dir = FindDataFile("kitti07-mini");
  if (!dir) GTEST_SKIP() << "kitti07-mini not found under " << DataDir();
  auto seq = OpenSequence(dir->string(), 3);
  ASSERT_TRUE(seq->Calibration().has_value());
  EXPECT_FALSE(seq->GroundTruth().empty());
  auto f0 = seq->Next(), f1 = seq->Next(), f2 = seq->Next(), f3 = seq->Next();
  ASSERT_TRUE(f0 && f1 && f2);
  EXPECT_FALSE(f3.has_value());  // max_frames = 3
  EXPECT_EQ(f0->gray.cols, 1226);
  EXPECT_NEAR(f1->stamp, 0.1038752, 1e-9);
}

TEST(Sequence, OpensImageFolderTumListAndVideo) {
  const fs::path dir = TempDir("folder");
  cv::Mat img(40, 60, CV_8UC3, cv::Scalar(10, 200, 30));
  cv::imwrite((dir / "b.png").string(), img);
  cv::imwrite((dir / "a.png").string(), img);
  auto seq = OpenSequence(dir.string(), 0, 5.0);
  auto a = seq->Next(), b = seq->Next();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(a->name, "a.png");
  EXPECT_DOUBLE_EQ(b->stamp, 0.2);
  EXPECT_EQ(a->gray.type(), CV_8UC1);

  std::ofstream(dir / "rgb.txt") << "# list\n12.5 b.png\n13.0 a.png\n";
  auto tum = OpenSequence(dir.string());
  auto t0 = tum->Next();
  ASSERT_TRUE(t0);
  EXPECT_EQ(t0->name, "b.png");
  EXPECT_DOUBLE_EQ(t0->stamp, 12.5);

  const fs::path video = dir / "v.avi";
  cv::VideoWriter writer(video.string(), cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 10, cv::Size(64, 48));
  if (!writer.isOpened()) GTEST_SKIP() << "no MJPG writer in this OpenCV build";
  for (int i = 0; i < 3; ++i) writer.write(cv::Mat(48, 64, CV_8UC3, cv::Scalar(i * 50, 0, 0)));
  writer.release();
  auto vid = OpenSequence(video.string());
  int n = 0;
  while (auto f = vid->Next()) {
    EXPECT_EQ(f->gray.type(), CV_8UC1);
    ++n;
  }
  EXPECT_EQ(n, 3);
}

TEST(Sequence, RefusesMissingOrBrokenInput) {
  EXPECT_THROW(OpenSequence("/nonexistent/covis"), InputError);
  const fs::path empty = TempDir("empty");
  EXPECT_THROW(OpenSequence(empty.string()), InputError);
  const fs::path broken = TempDir("broken");
  std::ofstream(broken / "x.png") << "not a png";
  auto seq = OpenSequence(broken.string());
  EXPECT_THROW(seq->Next(), InputError);
  std::ofstream(broken / "rgb.txt") << "1.0\n";
  EXPECT_THROW(OpenSequence(broken.string()), InputError);
}

}  // namespace
}  // namespace covis::sfm
