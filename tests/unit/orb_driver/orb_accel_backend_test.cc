// covis::Orb's backend registry with drivers/orb linked (covis_orb_accel): auto without a board and every backend
// whose accelerator is absent run the golden model with identical results and say so; without the registration,
// board / sim are a DeviceError.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "drivers/accel/accel.h"
#include "drivers/orb/orb_accel_backend.h"
#include "sw/core/error.h"
#include "sw/orb/orb.h"

namespace covis {
namespace {

cv::Mat Texture(int w, int h) {
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937 rng(3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      m.at<uint8_t>(y, x) = static_cast<uint8_t>(std::clamp(
          128 + static_cast<int>(60 * std::sin(x * 0.12) * std::cos(y * 0.08)) + static_cast<int>(rng() % 40) - 20, 0, 255));
  return m;
}

// No board: an empty sysfs tree.
drivers::AccelOptions NoBoard() {
  drivers::AccelOptions a;
  const auto root = std::filesystem::temp_directory_path() / "covis_orb_accel_backend_test_no_board";
  std::filesystem::create_directories(root);
  a.board.sysfs_root = (root / "sys").string();
  a.board.dev_root = (root / "dev").string();
  a.sim.twin.top = "loopback";  // a twin without the ORB IPs
  a.log = false;
  return a;
}

void ExpectSameAsSoftware(OrbBackendKind kind) {
  OrbOptions o;
  o.nfeatures = 300;
  o.backend = kind;
  cv::Ptr<Orb> orb = Orb::create(o);
  o.backend = OrbBackendKind::kSw;
  cv::Ptr<Orb> sw = Orb::create(o);
  const cv::Mat image = Texture(320, 240);
  std::vector<cv::KeyPoint> k1, k2;
  cv::Mat d1, d2;
  orb->detectAndCompute(image, cv::noArray(), k1, d1);
  sw->detectAndCompute(image, cv::noArray(), k2, d2);
  ASSERT_EQ(k1.size(), k2.size());
  ASSERT_GT(k1.size(), 50u);
  for (size_t i = 0; i < k1.size(); ++i) {
    EXPECT_EQ(k1[i].pt, k2[i].pt);
    EXPECT_EQ(k1[i].angle, k2[i].angle);
  }
  EXPECT_EQ(cv::norm(d1, d2, cv::NORM_HAMMING), 0.0);
  EXPECT_EQ(orb->backendName(), "sw");
  EXPECT_EQ(orb->last_run().backend, "software");
  EXPECT_EQ(orb->last_run().fabric_cycles, 0u);
  // compute() on given keypoints goes through the backend's Describe (the golden model on every backend).
  std::vector<cv::KeyPoint> given(k2.begin(), k2.begin() + 20);
  cv::Mat d3, d4;
  orb->compute(image, given, d3);
  std::vector<cv::KeyPoint> given2(k2.begin(), k2.begin() + 20);
  sw->compute(image, given2, d4);
  EXPECT_EQ(cv::norm(d3, d4, cv::NORM_HAMMING), 0.0);
}

TEST(OrbAccelBackend, IsRegisteredByLinkingCovisOrbAccel) { EXPECT_TRUE(OrbAcceleratorRegistered()); }

TEST(OrbAccelBackend, EveryBackendWithoutItsAcceleratorRunsTheGoldenModel) {
  drivers::SetDefaultAccelOptions(NoBoard());
  for (OrbBackendKind kind : {OrbBackendKind::kAuto, OrbBackendKind::kBoard, OrbBackendKind::kSim}) {
    SCOPED_TRACE(OrbBackendName(kind));
    ExpectSameAsSoftware(kind);
  }
  drivers::SetDefaultAccelOptions(drivers::AccelOptions{});
}

TEST(OrbAccelBackend, AcceleratedOrbOfFindsTheDriverBehindTheBackend) {
  drivers::SetDefaultAccelOptions(NoBoard());
  OrbOptions o;
  o.backend = OrbBackendKind::kAuto;
  cv::Ptr<Orb> orb = Orb::create(o);
  drivers::AcceleratedOrb* accelerated = drivers::AcceleratedOrbOf(orb->backend());
  ASSERT_NE(accelerated, nullptr);
  EXPECT_FALSE(accelerated->accelerated());
  o.backend = OrbBackendKind::kSw;
  cv::Ptr<Orb> sw = Orb::create(o);
  EXPECT_EQ(drivers::AcceleratedOrbOf(sw->backend()), nullptr);
  drivers::SetDefaultAccelOptions(drivers::AccelOptions{});
}

TEST(OrbAccelBackend, WithoutTheRegistrationBoardAndSimAreDeviceErrors) {
  RegisterOrbAccelerator(nullptr);
  OrbOptions o;
  o.backend = OrbBackendKind::kSim;
  EXPECT_THROW(Orb::create(o), DeviceError);
  o.backend = OrbBackendKind::kBoard;
  EXPECT_THROW(Orb::create(o), DeviceError);
  o.backend = OrbBackendKind::kAuto;
  EXPECT_EQ(Orb::create(o)->backendName(), "sw");
  RegisterOrbAccelerator([](const OrbOptions& options) { return drivers::CreateAcceleratedOrbBackend(options); });
  EXPECT_TRUE(OrbAcceleratorRegistered());
}

}  // namespace
}  // namespace covis
