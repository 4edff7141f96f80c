// covis::Orb's one factory (OrbBackend::Create): off is the golden model, every other choice the accelerated engine
// (sw/orb/orb_accel_engine.h); auto without a board, and board / sim set to fall back, run the golden model with
// identical results when the accelerator is absent and say so; board and sim otherwise fail with a DeviceError; a
// shared accelerator's options decide where a kernel runs.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "sw/accel/accelerator.h"
#include "sw/core/error.h"
#include "sw/orb/orb.h"
#include "sw/orb/orb_accel_engine.h"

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

// No board: an empty sysfs tree; a twin without the ORB IPs.
accel::AccelOptions NoBoard(accel::Backend backend, accel::OnFault on_fault = accel::OnFault::kDefault) {
  accel::AccelOptions a;
  a.backend = backend;
  a.on_fault = on_fault;
  const auto root = std::filesystem::temp_directory_path() / "covis_orb_accel_backend_test_no_board";
  std::filesystem::create_directories(root);
  a.board.sysfs_root = (root / "sys").string();
  a.board.dev_root = (root / "dev").string();
  a.sim.twin.top = "loopback";
  a.log = false;
  return a;
}

void ExpectSameAsSoftware(const accel::AccelOptions& accel) {
  OrbOptions o;
  o.nfeatures = 300;
  o.accel = accel;
  cv::Ptr<Orb> orb = Orb::create(o);
  o.accel.backend = accel::Backend::kOff;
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

TEST(OrbAccelBackend, OffIsTheGoldenModelAndEveryOtherChoiceTheEngine) {
  OrbOptions o;
  o.accel = NoBoard(accel::Backend::kOff);
  EXPECT_EQ(dynamic_cast<OrbAccelEngine*>(OrbBackend::Create(o).get()), nullptr);
  EXPECT_EQ(OrbBackend::Create(o)->Name(), "sw");
  o.accel = NoBoard(accel::Backend::kAuto);
  EXPECT_NE(dynamic_cast<OrbAccelEngine*>(OrbBackend::Create(o).get()), nullptr);
  o.accel = NoBoard(accel::Backend::kBoard, accel::OnFault::kFallBack);
  EXPECT_NE(dynamic_cast<OrbAccelEngine*>(OrbBackend::Create(o).get()), nullptr);
}

TEST(OrbAccelBackend, BoardAskedForAndAbsentIsADeviceError) {
  OrbOptions o;
  o.accel = NoBoard(accel::Backend::kBoard);
  try {
    OrbBackend::Create(o);
    FAIL() << "no DeviceError";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("--accel board: no UIO device named 'orb_level_accel'"), std::string::npos)
        << e.what();
  }
}

TEST(OrbAccelBackend, SimOnATwinWithoutTheOrbIpsIsADeviceErrorAtTheFirstExtraction) {
  if (!accel::TwinAvailable()) GTEST_SKIP() << "built without the twin";
  OrbOptions o;
  o.accel = NoBoard(accel::Backend::kSim);
  cv::Ptr<Orb> orb = Orb::create(o);
  std::vector<cv::KeyPoint> k;
  cv::Mat d;
  EXPECT_THROW(orb->detectAndCompute(Texture(320, 240), cv::noArray(), k, d), DeviceError);
}

TEST(OrbAccelBackend, EveryBackendWithoutItsAcceleratorRunsTheGoldenModelWhenItFallsBack) {
  ExpectSameAsSoftware(NoBoard(accel::Backend::kAuto));
  std::vector<accel::Backend> backends = {accel::Backend::kBoard};
  if (accel::TwinAvailable()) backends.push_back(accel::Backend::kSim);
  for (accel::Backend b : backends) {
    SCOPED_TRACE(accel::BackendName(b));
    ExpectSameAsSoftware(NoBoard(b, accel::OnFault::kFallBack));
  }
}

TEST(OrbAccelBackend, TheEngineBehindTheBackendSaysWhySoftwareRuns) {
  OrbOptions o;
  o.accel = NoBoard(accel::Backend::kAuto);
  cv::Ptr<Orb> orb = Orb::create(o);
  auto* engine = dynamic_cast<OrbAccelEngine*>(&orb->backend());
  ASSERT_NE(engine, nullptr);
  EXPECT_FALSE(engine->accelerated());
  EXPECT_EQ(engine->platform(), nullptr);
  EXPECT_NE(engine->fallback().software_reason().find("no UIO device 'orb_level_accel'"), std::string::npos)
      << engine->fallback().software_reason();
  o.accel.backend = accel::Backend::kOff;
  cv::Ptr<Orb> sw = Orb::create(o);
  EXPECT_EQ(dynamic_cast<OrbAccelEngine*>(&sw->backend()), nullptr);
}

TEST(OrbAccelBackend, ASharedAcceleratorDecidesWhereItRuns) {
  OrbOptions o;
  o.accel = NoBoard(accel::Backend::kAuto);
  // The pipeline's accelerator is off: the golden model, whatever the ORB options say.
  const auto off = accel::Accelerator::Create(NoBoard(accel::Backend::kOff));
  EXPECT_EQ(dynamic_cast<OrbAccelEngine*>(OrbBackend::Create(o, off).get()), nullptr);
  // A board accelerator set to fall back: the engine, on that accelerator.
  const auto board = accel::Accelerator::Create(NoBoard(accel::Backend::kBoard, accel::OnFault::kFallBack));
  o.accel.backend = accel::Backend::kOff;
  const std::unique_ptr<OrbBackend> backend = OrbBackend::Create(o, board);
  ASSERT_NE(dynamic_cast<OrbAccelEngine*>(backend.get()), nullptr);
  EXPECT_EQ(dynamic_cast<OrbAccelEngine*>(backend.get())->fallback().accelerator(), board);
  // The board is absent: that was the engine's first fault, shared with every engine of the accelerator.
  EXPECT_EQ(board->FaultCount(OrbKernelSite().kernel), 1);
  EXPECT_THROW(OrbBackend::Create([] {
                 OrbOptions bad;
                 bad.nlevels = 9;
                 return bad;
               }()),
               InputError);
}

}  // namespace
}  // namespace covis
