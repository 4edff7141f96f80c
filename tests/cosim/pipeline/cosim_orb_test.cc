// CosimOrb on the PL twin: the FAST IP's corners of every pyramid level checked against the golden model, the
// output equal to covis::Orb in software, a silently corrupting DDR (the twin's fault injection) caught, and the
// ORB accelerator chosen by auto when the twin has it.
#include "sw/pipeline/cosim_orb.h"

#include <cstring>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sim/device/sim_platform.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/orb/orb.h"
#include "tests/support/test_data.h"

namespace covis::pipeline {
namespace {

std::shared_ptr<accel::Accelerator> Sim() {
  accel::AccelOptions o;
  o.backend = accel::Backend::kSim;
  o.log = false;
  return accel::Accelerator::Create(o);
}

OrbOptions Options() {
  OrbOptions o;
  o.nfeatures = 1000;
  o.accel.backend = accel::Backend::kOff;
  return o;
}

cv::Mat Rectangles() {
  cv::Mat img(240, 320, CV_8UC1, cv::Scalar(40));
  for (int i = 0; i < 30; ++i)
    cv::rectangle(img, {10 * i % 300, 7 * i % 220, 15, 12}, cv::Scalar(60 + 6 * i), cv::FILLED);
  return img;
}

std::vector<cv::Mat> Images() {
  std::vector<cv::Mat> out;
  for (const auto& img : test::AllRealImages()) {
    if (img.name != "graf1" && img.name != "box_in_scene") continue;
    cv::Mat g = test::LoadGrayOrEmpty(img.path);
    if (!g.empty()) out.push_back(g);
  }
  for (const auto& img : test::KittiFrames(1)) {
    cv::Mat g = test::LoadGrayOrEmpty(img.path);
    if (!g.empty()) out.push_back(g);
  }
  return out;
}

TEST(CosimOrbTest, EqualsSoftwareOrbOnRealImages) {
  const std::vector<cv::Mat> images = Images();
  COVIS_REQUIRE_DATA(images);
  CosimOrb cosim(Options(), Sim(), DetectorHardware::kFastIp);
  ASSERT_FALSE(cosim.whole_orb_on_fabric());
  cv::Ptr<Orb> golden = Orb::create(Options());
  for (size_t i = 0; i < images.size(); ++i) {
    std::vector<cv::KeyPoint> kh, kg;
    cv::Mat dh, dg;
    cosim.detectAndCompute(images[i], cv::noArray(), kh, dh);
    golden->detectAndCompute(images[i], cv::noArray(), kg, dg);
    ASSERT_EQ(kh.size(), kg.size()) << i;
    ASSERT_GT(kh.size(), 100u) << i;
    for (size_t k = 0; k < kh.size(); ++k) {
      ASSERT_EQ(kh[k].pt, kg[k].pt) << i << " " << k;
      ASSERT_EQ(kh[k].octave, kg[k].octave) << i << " " << k;
      ASSERT_EQ(kh[k].angle, kg[k].angle) << i << " " << k;
      ASSERT_EQ(kh[k].response, kg[k].response) << i << " " << k;
    }
    ASSERT_EQ(dh.size(), dg.size());
    EXPECT_EQ(std::memcmp(dh.data, dg.data, dh.total()), 0) << i;
    const AccelRunStats& run = cosim.last_run();
    EXPECT_EQ(run.backend, "sim");
    // Every level streams its pixels once: at least one cycle per pixel of level 0.
    EXPECT_GE(run.fabric_cycles, static_cast<uint64_t>(images[i].total())) << i;
    EXPECT_EQ(run.clock_hz, 150e6);
  }
  EXPECT_EQ(cosim.totals().calls, static_cast<int>(images.size()));
  EXPECT_GT(cosim.totals().items, 0u);
}

TEST(CosimOrbTest, SyntheticImageWithMask) {
  const cv::Mat img = Rectangles();
  cv::Mat mask(img.size(), CV_8UC1, cv::Scalar(255));
  mask(cv::Rect(0, 0, 160, 240)).setTo(0);
  OrbOptions o = Options();
  o.nlevels = 3;
  CosimOrb cosim(o, Sim(), DetectorHardware::kFastIp);
  std::vector<cv::KeyPoint> kh, kg;
  cv::Mat dh, dg;
  cosim.detectAndCompute(img, mask, kh, dh);
  Orb::create(o)->detectAndCompute(img, mask, kg, dg);
  ASSERT_EQ(kh.size(), kg.size());
  ASSERT_GT(kh.size(), 0u);
  for (const auto& k : kh) EXPECT_GE(k.pt.x, 150.f);
  EXPECT_EQ(std::memcmp(dh.data, dg.data, dh.total()), 0);
}

TEST(CosimOrbTest, CorruptingDdrIsCaught) {
  const cv::Mat img = Rectangles();
  OrbOptions o = Options();
  o.nlevels = 2;
  CosimOrb cosim(o, Sim(), DetectorHardware::kFastIp);
  auto* sim = dynamic_cast<sim::SimPlatform*>(cosim.fast_platform());
  ASSERT_NE(sim, nullptr);
  // The corner records the IP writes come back with bits flipped: either the driver rejects them (a device
  // fault, which --accel sim does not fall back from) or they are valid but wrong (a mismatch). Both must stop
  // the cosimulation.
  sim->twin().ddr().faults().write_xor = 0x0000000100000001ull;
  std::vector<cv::KeyPoint> k;
  cv::Mat d;
  try {
    cosim.detectAndCompute(img, cv::noArray(), k, d);
    FAIL() << "the corrupted records were taken";
  } catch (const CosimMismatch&) {
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("expected the terminator"), std::string::npos) << e.what();
  }
}

TEST(CosimOrbTest, SoftwareAccelIsRejected) {
  accel::AccelOptions off;
  off.backend = accel::Backend::kOff;
  EXPECT_THROW(CosimOrb(Options(), accel::Accelerator::Create(off)), covis::InputError);
  EXPECT_THROW(CosimOrb(Options(), nullptr), covis::InputError);
}

// auto: the twin has the ORB IPs, so the whole of ORB runs on them (the probe extraction on a generated image
// answered), every call checked against the golden model.
TEST(CosimOrbTest, AutoPicksTheOrbAcceleratorOfTheTwin) {
  const cv::Mat img = Rectangles();
  OrbOptions o = Options();
  o.nfeatures = 300;
  CosimOrb cosim(o, Sim());
  ASSERT_TRUE(cosim.whole_orb_on_fabric()) << cosim.hardware();
  EXPECT_EQ(cosim.fast_platform(), nullptr);
  std::vector<cv::KeyPoint> kh, kg;
  cv::Mat dh, dg;
  cosim.detectAndCompute(img, cv::noArray(), kh, dh);
  Orb::create(o)->detectAndCompute(img, cv::noArray(), kg, dg);
  ASSERT_EQ(kh.size(), kg.size());
  ASSERT_GT(kh.size(), 0u);
  EXPECT_EQ(std::memcmp(dh.data, dg.data, dh.total()), 0);
  EXPECT_EQ(cosim.last_run().backend, "sim");
  EXPECT_GT(cosim.last_run().fabric_cycles, static_cast<uint64_t>(img.total()));
  EXPECT_EQ(cosim.totals().calls, 1);
}

}  // namespace
}  // namespace covis::pipeline
