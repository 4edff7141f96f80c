#include "sw/slam/feature_lifting.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "sw/slam/depth_registration.h"
#include "sw/slam/rgbd_images.h"

namespace covis::slam {
namespace {

RgbdCamera TumCamera() { return RgbdCamera{}; }

// Depth of a plane at `z` metres everywhere, stored with the camera's scale.
cv::Mat RawPlane(const RgbdCamera& camera, double z) {
  return cv::Mat(camera.depth.height, camera.depth.width, CV_16UC1, cv::Scalar(std::lround(z * camera.depth_scale)));
}

cv::KeyPoint At(float u, float v, int octave = 0) { return cv::KeyPoint(cv::Point2f(u, v), 31.0f, -1, 0, octave); }

cv::Mat Descriptors(int n) {
  cv::Mat d(n, 32, CV_8U);
  for (int i = 0; i < n; ++i) d.row(i).setTo(cv::Scalar(i));
  return d;
}

TEST(DepthToMetres, InvalidCodesAndOutOfRangeDepthBecomeNaNNeverZero) {
  const RgbdCamera camera = TumCamera();  // scale 5000, range 0.3 .. 5 m
  cv::Mat raw(1, 6, CV_16UC1);
  raw.at<uint16_t>(0, 0) = 0;       // no return
  raw.at<uint16_t>(0, 1) = 65535;   // no return (7-Scenes)
  raw.at<uint16_t>(0, 2) = 1000;    // 0.2 m: nearer than the sensor measures
  raw.at<uint16_t>(0, 3) = 30000;   // 6 m: beyond the range
  raw.at<uint16_t>(0, 4) = 5000;    // 1 m
  raw.at<uint16_t>(0, 5) = 25000;   // 5 m, the limit itself
  const cv::Mat m = DepthToMetres(raw, camera);
  for (int u = 0; u < 4; ++u) EXPECT_TRUE(std::isnan(m.at<float>(0, u))) << u;
  EXPECT_FLOAT_EQ(m.at<float>(0, 4), 1.0f);
  EXPECT_FLOAT_EQ(m.at<float>(0, 5), 5.0f);
  RgbdCamera kitchen = camera;
  kitchen.depth_scale = 1000;
  EXPECT_FLOAT_EQ(DepthToMetres(raw, kitchen).at<float>(0, 2), 1.0f);  // 1000 mm
}

TEST(LiftFeatures, SkipsKeypointsWithoutValidDepthAndLiftsTheOthersOnTheirRays) {
  const RgbdCamera camera = TumCamera();
  cv::Mat raw = RawPlane(camera, 2.0);
  raw(cv::Rect(0, 0, 100, 100)).setTo(0);          // no return
  raw(cv::Rect(500, 0, 140, 100)).setTo(65535);    // no return (other code)
  raw(cv::Rect(0, 380, 100, 100)).setTo(30000);    // 6 m: out of range
  const cv::Mat depth = MapDepthToColor(DepthToMetres(raw, camera), camera);
  const std::vector<cv::KeyPoint> kps = {At(50, 50), At(550, 50), At(50, 430), At(320.4f, 240.2f, 3), At(-5, 10), At(700, 10)};
  const LiftedFeatures f = LiftFeatures(kps, Descriptors(6), depth, camera, LiftingOptions{});
  EXPECT_EQ(f.detected, 6);
  ASSERT_EQ(f.size(), 1u);
  EXPECT_EQ(f.descriptors.rows, 1);
  EXPECT_EQ(f.descriptors.at<uint8_t>(0, 0), 3);  // the descriptor row of the keypoint that was kept
  const Eigen::Vector3d expected = 2.0 * camera.color.Ray(320.4, 240.2);
  EXPECT_LT((f.points[0] - expected).norm(), 1e-6);
  for (const Eigen::Vector3d& p : f.points) EXPECT_GT(p.norm(), camera.min_depth);  // never a point at the origin
  // The covariance: axial 1.425e-3 z^2, lateral one pixel at level 3 (1.2^3 px) at 2 m.
  EXPECT_NEAR(std::sqrt(f.covariances[0](2, 2)), 1.425e-3 * 4.0, 1e-9);
  EXPECT_NEAR(std::sqrt(f.covariances[0](0, 0)), 2.0 * std::pow(1.2, 3) / camera.color.fx, 1e-5);
}

TEST(LiftFeatures, DropsKeypointsOnADepthEdgeAndKeepsThoseOnASlope) {
  const RgbdCamera camera = TumCamera();
  cv::Mat raw(camera.depth.height, camera.depth.width, CV_16UC1);
  for (int v = 0; v < raw.rows; ++v) {
    for (int u = 0; u < raw.cols; ++u) {
      // Left half: a wall at 3 m. Right half: a slope from 1.5 m rising 2 mm per pixel.
      const double z = u < 320 ? 3.0 : 1.5 + 0.002 * (u - 320);
      raw.at<uint16_t>(v, u) = static_cast<uint16_t>(std::lround(z * camera.depth_scale));
    }
  }
  const cv::Mat depth = DepthToMetres(raw, camera);
  const std::vector<cv::KeyPoint> kps = {At(319, 200), At(321, 200), At(450, 200), At(100, 200)};
  const LiftedFeatures f = LiftFeatures(kps, Descriptors(4), depth, camera, LiftingOptions{});
  ASSERT_EQ(f.size(), 2u);  // the two next to the 1.5 m jump are not lifted
  EXPECT_NEAR(f.points[0].z(), 1.5 + 0.002 * 130, 1e-3);
  EXPECT_NEAR(f.points[1].z(), 3.0, 1e-3);
}

TEST(MapDepthToColor, MapsThroughTheDepthCameraAndLiftingReturnsTheDepthCameraPoint) {
  RgbdCamera camera;
  camera.depth_scale = 1000;
  camera.depth = {585, 585, 320, 240, 640, 480};
  camera.color = {525, 525, 320, 240, 640, 480};
  camera.color_from_depth.translation() = Eigen::Vector3d(-0.025, 0, 0);
  ASSERT_FALSE(camera.Registered());
  const cv::Mat raw = RawPlane(camera, 2.0);
  const cv::Mat in_color = MapDepthToColor(DepthToMetres(raw, camera), camera);
  ASSERT_EQ(in_color.size(), cv::Size(640, 480));
  // The depth camera sees a narrower field (585 px focal) than the colour camera: the colour image's border has
  // no depth, its centre has the plane's.
  EXPECT_TRUE(std::isnan(in_color.at<float>(240, 5)));
  EXPECT_NEAR(in_color.at<float>(240, 320), 2.0f, 1e-6);
  // A point of the depth camera, seen by the colour camera, lifts back to itself (to the pixel's rounding).
  const Eigen::Vector3d p_depth = 2.0 * camera.depth.Ray(400, 300);
  const Eigen::Vector2d uv = camera.color.Project(camera.color_from_depth * p_depth);
  const LiftedFeatures f =
      LiftFeatures({At(static_cast<float>(uv.x()), static_cast<float>(uv.y()))}, Descriptors(1), in_color, camera, LiftingOptions{});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_LT((f.points[0] - p_depth).norm(), 1e-4);
  // Registered cameras share the depth image as it is.
  const RgbdCamera tum;
  const cv::Mat d = DepthToMetres(RawPlane(tum, 1.0), tum);
  EXPECT_EQ(MapDepthToColor(d, tum).data, d.data);
}

TEST(CheckRegistration, ScoresSilhouettesOnTheColourOutlineAboveShiftedOnes) {
  RgbdCamera camera;
  camera.depth = {585, 585, 320, 240, 640, 480};
  camera.color = {525, 525, 320, 240, 640, 480};
  // A 1 m box in front of a 2 m wall, seen by the depth camera.
  cv::Mat depth(480, 640, CV_32FC1, cv::Scalar(2.0f));
  depth(cv::Rect(250, 180, 140, 120)).setTo(1.0f);
  // The colour camera sees the box where the mapping puts it (focal ratio 525/585 about the centre), or 12 px off.
  const auto colour_box = [&](int shift) {
    cv::Mat gray(480, 640, CV_8UC1, cv::Scalar(40));
    const auto at = [](double d) { return static_cast<int>(std::lround(320 + (d - 320) * 525.0 / 585.0)); };
    const int x0 = at(250) + shift, x1 = at(390) + shift, y0 = static_cast<int>(std::lround(240 + (180 - 240) * 525.0 / 585.0));
    const int y1 = static_cast<int>(std::lround(240 + (300 - 240) * 525.0 / 585.0));
    gray(cv::Rect(x0, y0, x1 - x0, y1 - y0)).setTo(200);
    return gray;
  };
  const RegistrationCheck aligned = CheckRegistration(depth, colour_box(0), camera);
  const RegistrationCheck shifted = CheckRegistration(depth, colour_box(12), camera);
  EXPECT_GT(aligned.silhouette_pixels, 400);
  EXPECT_GT(aligned.silhouette_gradient, 5 * aligned.mean_gradient);
  EXPECT_LT(shifted.silhouette_gradient, 0.6 * aligned.silhouette_gradient);
}

TEST(RgbdCamera, ParsesAndChecksIntrinsics) {
  const PinholeIntrinsics k = ParseIntrinsics("585,585,320,240", "--depth-intrinsics");
  EXPECT_EQ(k.fx, 585);
  EXPECT_EQ(k.width, 640);
  EXPECT_EQ(ParseIntrinsics("500,500,400,300,800,600", "--x").height, 600);
  EXPECT_THROW(ParseIntrinsics("585,585,320", "--x"), InputError);
  EXPECT_THROW(ParseIntrinsics("585,585,320,abc", "--x"), InputError);
  EXPECT_THROW(ParseIntrinsics("-1,585,320,240", "--x"), InputError);
  EXPECT_THROW(ParseIntrinsics("585,585,900,240", "--x"), InputError);  // principal point outside the image
  RgbdCamera c;
  c.min_depth = 2;
  c.max_depth = 1;
  EXPECT_THROW(c.Check(), InputError);
}

}  // namespace
}  // namespace covis::slam
