// Validation of the default options on real data other than KITTI (nothing is tuned per sequence): the first 200
// frames of 7-Scenes redkitchen (hand-held Kinect colour, uncalibrated: the usual fx = fy = 525 assumption, ground
// truth of the depth camera, which is not registered to colour -- so the bound is loose). Prints the report.
#include <unistd.h>

#include <cstdio>

#include <gtest/gtest.h>
#include <opencv2/core/persistence.hpp>

#include "sw/core/data_dir.h"
#include "sw/sfm/run.h"

namespace covis::sfm {
namespace {
namespace fs = std::filesystem;

TEST(RealSequence, SevenScenesRedKitchenTracksWithDefaults) {
  const auto dir = FindDataFile("7scenes-redkitchen");
  if (!dir) GTEST_SKIP() << "7scenes-redkitchen not found under " << DataDir();
  const fs::path calib = fs::temp_directory_path() / ("covis_7scenes_" + std::to_string(::getpid()) + ".yaml");
  {
    cv::FileStorage out(calib.string(), cv::FileStorage::WRITE);
    out << "camera_matrix" << (cv::Mat_<double>(3, 3) << 525, 0, 320, 0, 525, 240, 0, 0, 1);
  }
  RunOptions o;
  o.data = dir->string();
  o.calibration = calib;
  o.max_frames = 200;
  const RunReport r = RunSfm(o);
  std::printf("%s", FormatReport(r).c_str());
  fs::remove(calib);
  EXPECT_FALSE(r.failed);
  EXPECT_GE(r.tracked, 180) << "more than 10 % of the frames without a pose";
  ASSERT_TRUE(r.ate.has_value());
  // Hand-held, 200 frames: the Sim(3)-aligned error must stay a small fraction of the path.
  EXPECT_LT(r.ate->translation.rmse, 0.10 * r.ground_truth_length);
}

}  // namespace
}  // namespace covis::sfm
