#include "sw/sfm/camera.h"

#include <unistd.h>

#include <fstream>

#include <gtest/gtest.h>
#include <opencv2/calib3d.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"

namespace covis::sfm {
namespace {

std::filesystem::path Temp(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("covis_cam_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

TEST(Camera, ReadsKittiCalib) {
  const auto calib = FindDataFile("kitti07-mini/calib.txt");
  if (!calib) GTEST_SKIP() << "kitti07-mini not found under " << DataDir();
  const Camera cam = ReadCalibration(*calib);
  EXPECT_DOUBLE_EQ(cam.fx, 707.0912);
  EXPECT_DOUBLE_EQ(cam.fy, 707.0912);
  EXPECT_DOUBLE_EQ(cam.cx, 601.8873);
  EXPECT_DOUBLE_EQ(cam.cy, 183.1104);
  EXPECT_FALSE(cam.HasDistortion());
}

TEST(Camera, ReadsOpenCvYamlAndUndistortsLikeOpenCv) {
  const auto path = Temp("cam.yaml",
                         "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\ncamera_matrix: !!opencv-matrix\n"
                         "   rows: 3\n   cols: 3\n   dt: d\n   data: [ 500., 0., 320., 0., 510., 240., 0., 0., 1. ]\n"
                         "distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n"
                         "   data: [ -0.2, 0.05, 0.001, -0.001, 0. ]\n");
  const Camera cam = ReadCalibration(path);
  EXPECT_DOUBLE_EQ(cam.fy, 510.0);
  EXPECT_EQ(cam.width, 640);
  ASSERT_TRUE(cam.HasDistortion());
  // Distort an ideal point with OpenCV's model, undistort it back.
  const std::vector<cv::Point3d> ray = {{0.4, -0.3, 1.0}};
  std::vector<cv::Point2d> distorted;
  cv::projectPoints(ray, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cam.K(), cam.distortion, distorted);
  const auto undistorted = cam.Undistort({cv::Point2f(static_cast<float>(distorted[0].x), static_cast<float>(distorted[0].y))});
  EXPECT_NEAR(undistorted[0].x, 500 * 0.4 + 320, 0.05);
  EXPECT_NEAR(undistorted[0].y, 510 * -0.3 + 240, 0.05);
}

TEST(Camera, RefusesBadCalibration) {
  EXPECT_THROW(ReadCalibration("/nonexistent/calib.txt"), InputError);
  EXPECT_THROW(ReadCalibration(Temp("p0.txt", "P0: 1 2 3\n")), InputError);
  EXPECT_THROW(ReadCalibration(Temp("neg.txt", "P0: -1 0 0 0 0 1 0 0 0 0 1 0\n")), InputError);
  EXPECT_THROW(ReadCalibration(Temp("nok.yaml", "%YAML:1.0\n---\nfoo: 1\n")), InputError);
  EXPECT_THROW(ReadCalibration(Temp("garbage.yaml", "this is : : not yaml [\n")), InputError);
}

// Found by fuzz_calibration: OpenCV's matrix reader throws cv::Exception for data that does not fill rows x cols,
// and an image size beyond int's range came back as a negative width.
TEST(Camera, MalformedYamlNodesAreInputErrors) {
  const std::string k = "camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n   data: [ ";
  EXPECT_THROW(ReadCalibration(Temp("short.yaml", "%YAML:1.0\n---\n" + k + "525., 0., 319.5, 0. ]\n")), InputError);
  const std::string full = k + "525., 0., 319.5, 0., 525., 239.5, 0., 0., 1. ]\n";
  EXPECT_THROW(ReadCalibration(Temp("huge.yaml", "%YAML:1.0\n---\nimage_width: 1e300\n" + full)), InputError);
  EXPECT_THROW(ReadCalibration(Temp("negative.yaml", "%YAML:1.0\n---\nimage_height: -480\n" + full)), InputError);
  // OpenCV allocates the declared rows x cols before it looks at the data.
  EXPECT_THROW(ReadCalibration(Temp("declared.yaml", "%YAML:1.0\n---\ncamera_matrix: !!opencv-matrix\n   rows: 3\n"
                                                     "   cols: 1000000000\n   dt: d\n   data: [ 1. ]\n")),
               InputError);
  // OpenCV's YAML parser did not return on this file (the NUL byte in the third line).
  const std::string nul_file("%YAML:1.K\n---\x8aimage_width :640\nim,\0<N5covis10Inp[ 6.1, -0.2, 0., 0 ]\n", 69);
  EXPECT_THROW(ReadCalibration(Temp("nul.yaml", nul_file)), InputError);
  // OpenCV's operator[] asserts on a top level that is no map; its parser throws std::length_error on the second.
  EXPECT_THROW(ReadCalibration(Temp("list.yaml", "%YAML:1.0\n- 1\n- 2\n")), InputError);
  EXPECT_THROW(ReadCalibration(Temp("length.yaml", "%YAML:1.\n   s:0\n   :")), InputError);
  EXPECT_THROW(ReadCalibration(Temp("marker.yaml", "%YAML:1.0\n---r:0\n-- -\n")), InputError);  // did not return
  const Camera camera = ReadCalibration(Temp("sized.yaml", "%YAML:1.0\n---\nimage_width: 640\nimage_height: 480\n" + full));
  EXPECT_EQ(camera.width, 640);
  EXPECT_EQ(camera.height, 480);
}

}  // namespace
}  // namespace covis::sfm
