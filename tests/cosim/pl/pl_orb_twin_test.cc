// The "orb" PL top (hw/top/rtl/pl_orb_top.sv) through the device interface, as the ORB driver sees it: the slots it
// lists, ID registers, one orb_level pass on a real KITTI frame through GP0 + HP0 (arbiter in the path) against the
// golden model, and, when the orb_patch RTL is in the build, both IPs running at the same time on the shared HP
// port (orb_level on level 1 while orb_patch scores level 0's corners), each result checked against the golden.

#include <chrono>
#include <cstring>

#include <gtest/gtest.h>

#include "drivers/orb/orb_records.h"
#include "regs/orb_level_regs.h"
#include "sim/device/sim_platform.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/harris_score.h"
#include "sw/orb/linear_exact_resize.h"
#include "sw/orb/orb_frame_plan.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_accel_engine.h"
#include "tests/support/test_data.h"
#ifdef COVIS_TWIN_ORB_HAS_PATCH
#include "regs/orb_patch_regs.h"
#endif

namespace covis::drivers {
namespace {

namespace lr = covis::regs::orb_level;
using sim::SimOptions;
using sim::SimPlatform;
using std::chrono::microseconds;

sim::SimOptions OrbTop(double stalls = 0.0) {
  sim::SimOptions options;
  options.twin.top = "orb";
  if (stalls > 0) options.twin.ddr.SetAllStalls(stalls, 21);
  return options;
}

struct LevelBuffers {
  std::unique_ptr<DmaBuffer> src, blur, next, corners, coefs;
  uint32_t stride = 0, next_stride = 0;
};

uint32_t Stride(int width) { return static_cast<uint32_t>((width + 63) & ~63); }

// Uploads `level`, programs orb_level for it (resize to plan.next_size) and starts it; the caller waits.
LevelBuffers StartLevel(Platform& platform, Device& dev, const cv::Mat& level, const OrbLevelPlan& plan) {
  LevelBuffers b;
  b.stride = Stride(level.cols);
  b.next_stride = Stride(std::max(1, plan.next_size.width));
  b.src = platform.Allocate(size_t(b.stride) * level.rows, 64);
  b.blur = platform.Allocate(size_t(b.stride) * level.rows, 64);
  b.next = platform.Allocate(size_t(b.next_stride) * std::max(1, plan.next_size.height), 64);
  b.corners = platform.Allocate(4u << 14, 64);
  const std::vector<uint32_t> coefs = orb_frame::CoefWords(plan.resize_taps);
  b.coefs = platform.Allocate(4 * std::max<size_t>(2, coefs.size()), 64);
  for (int y = 0; y < level.rows; ++y) std::memcpy(b.src->data() + size_t(y) * b.stride, level.ptr(y), level.cols);
  if (!coefs.empty()) std::memcpy(b.coefs->data(), coefs.data(), 4 * coefs.size());
  b.src->SyncForDevice();
  b.coefs->SyncForDevice();
  dev.Write32(lr::kSrcAddr, uint32_t(b.src->bus_address()));
  dev.Write32(lr::kSrcStride, b.stride);
  dev.Write32(lr::kWidth, level.cols);
  dev.Write32(lr::kHeight, level.rows);
  dev.Write32(lr::kThreshold, 20);
  dev.Write32(lr::kEdge, 31);
  dev.Write32(lr::kCornerAddr, uint32_t(b.corners->bus_address()));
  dev.Write32(lr::kCornerCapacity, 1u << 14);
  dev.Write32(lr::kBlurAddr, uint32_t(b.blur->bus_address()));
  dev.Write32(lr::kBlurStride, b.stride);
  dev.Write32(lr::kNextAddr, uint32_t(b.next->bus_address()));
  dev.Write32(lr::kNextStride, b.next_stride);
  dev.Write32(lr::kNextWidth, plan.next_size.width);
  dev.Write32(lr::kNextHeight, plan.next_size.height);
  dev.Write32(lr::kCoefAddr, uint32_t(b.coefs->bus_address()));
  dev.Write32(lr::kGie, 1);
  dev.Write32(lr::kIer, lr::kIrqDone);
  dev.EnableInterrupt();
  dev.Write32(lr::kCtrl, lr::kCtrlStart);
  return b;
}

// Waits for orb_level, acknowledges it and checks its three outputs against the golden model.
void FinishAndCheckLevel(Device& dev, LevelBuffers& b, const cv::Mat& level, const OrbLevelPlan& plan) {
  ASSERT_TRUE(dev.WaitInterrupt(microseconds(100'000))) << "orb_level did not finish";
  dev.Write32(lr::kIsr, lr::kIrqDone);
  EXPECT_EQ(dev.Read32(lr::kStatus), 0u);
  OrbOptions options;
  const std::vector<FastCorner> golden = DetectOrbLevelCorners(level, cv::Mat(), options);
  const uint32_t count = dev.Read32(lr::kCornerCount);
  ASSERT_EQ(count, golden.size());
  b.corners->SyncForCpu();
  b.blur->SyncForCpu();
  b.next->SyncForCpu();
  EXPECT_EQ(orb_frame::ToFastCorners(UnpackOrbCorners(reinterpret_cast<const uint32_t*>(b.corners->data()), count)),
            golden);
  const cv::Mat blur(level.size(), CV_8UC1, b.blur->data(), b.stride);
  EXPECT_EQ(cv::countNonZero(blur != GaussianBlur7(level)), 0);
  if (plan.next_size.width > 0) {
    const cv::Mat next(plan.next_size, CV_8UC1, b.next->data(), b.next_stride);
    EXPECT_EQ(cv::countNonZero(next != ResizeLinearExact(level, plan.next_size)), 0);
  }
  std::printf("[ cycles   ] orb top, level %dx%d: %u cycles (orb_level CYCLES)\n", level.cols, level.rows,
              dev.Read32(lr::kCycles));
}

TEST(PlOrbTwinTest, ListsTheOrbDevices) {
  sim::SimPlatform platform(OrbTop());
  std::vector<std::string> names;
  for (const DeviceInfo& d : platform.List()) names.push_back(d.name);
  ASSERT_GE(names.size(), 1u);
  EXPECT_EQ(names[0], "orb_level_accel");
  auto level = platform.Open("orb_level_accel");
  EXPECT_EQ(level->info().base_address, 0x4000'0000u);
  EXPECT_EQ(level->Read32(lr::kId), lr::kIdValue);
#ifdef COVIS_TWIN_ORB_HAS_PATCH
  ASSERT_EQ(names.size(), 2u);
  EXPECT_EQ(names[1], "orb_patch_accel");
  auto patch = platform.Open("orb_patch_accel");
  EXPECT_EQ(patch->info().base_address, 0x4001'0000u);
  EXPECT_EQ(patch->Read32(covis::regs::orb_patch::kId), covis::regs::orb_patch::kIdValue);
#else
  EXPECT_EQ(names.size(), 1u);
  // Slot 1 is decoded but empty: the crossbar answers DECERR.
  uint32_t value = 0;
  EXPECT_EQ(platform.twin().Read32(0x4001'0000u, &value), sim::AxiResp::kDecErr);
#endif
}

TEST(PlOrbTwinTest, LevelPassOnKittiUnderStalls) {
  const auto frames = test::KittiFrames(1);
  COVIS_REQUIRE_DATA(frames);
  const cv::Mat gray = test::LoadGrayOrEmpty(frames[0].path);
  ASSERT_FALSE(gray.empty());
  const OrbFramePlan plan = MakeOrbFramePlan(gray.size(), OrbOptions{});
  sim::SimPlatform platform(OrbTop(0.2));
  auto dev = platform.Open("orb_level_accel");
  LevelBuffers b = StartLevel(platform, *dev, gray, plan.levels[0]);
  FinishAndCheckLevel(*dev, b, gray, plan.levels[0]);
}

#ifdef COVIS_TWIN_ORB_HAS_PATCH
TEST(PlOrbTwinTest, BothIpsShareTheHpPort) {
  namespace pr = covis::regs::orb_patch;
  const auto frames = test::KittiFrames(1);
  COVIS_REQUIRE_DATA(frames);
  const cv::Mat level0 = test::LoadGrayOrEmpty(frames[0].path);
  ASSERT_FALSE(level0.empty());
  const OrbFramePlan plan = MakeOrbFramePlan(level0.size(), OrbOptions{});
  const cv::Mat level1 = ResizeLinearExact(level0, plan.levels[0].next_size);
  // Level 0's corners (golden) are the patch engine's keypoints; its level image is in DDR for it.
  const std::vector<FastCorner> corners = DetectOrbLevelCorners(level0, cv::Mat(), OrbOptions{});
  ASSERT_GT(corners.size(), 100u);

  sim::SimPlatform platform(OrbTop(0.2));
  auto level_dev = platform.Open("orb_level_accel");
  auto patch_dev = platform.Open("orb_patch_accel");
  const uint32_t stride0 = Stride(level0.cols);
  auto img0 = platform.Allocate(size_t(stride0) * level0.rows, 64);
  for (int y = 0; y < level0.rows; ++y) std::memcpy(img0->data() + size_t(y) * stride0, level0.ptr(y), level0.cols);
  auto kps = platform.Allocate(4 * corners.size(), 64);
  auto out = platform.Allocate(8 * corners.size(), 64);
  for (size_t i = 0; i < corners.size(); ++i) {
    const uint32_t r = PackOrbCorner(corners[i].x, corners[i].y, corners[i].score);
    std::memcpy(kps->data() + 4 * i, &r, 4);
  }
  img0->SyncForDevice();
  kps->SyncForDevice();
  patch_dev->Write32(pr::kMode, 0);
  patch_dev->Write32(pr::kLevelAddr, uint32_t(img0->bus_address()));
  patch_dev->Write32(pr::kLevelStride, stride0);
  patch_dev->Write32(pr::kWidth, level0.cols);
  patch_dev->Write32(pr::kHeight, level0.rows);
  patch_dev->Write32(pr::kKpAddr, uint32_t(kps->bus_address()));
  patch_dev->Write32(pr::kKpCount, uint32_t(corners.size()));
  patch_dev->Write32(pr::kOutAddr, uint32_t(out->bus_address()));
  patch_dev->Write32(pr::kGie, 1);
  patch_dev->Write32(pr::kIer, pr::kIrqDone);
  patch_dev->EnableInterrupt();

  // orb_level on level 1 first, then orb_patch on level 0: both run at once.
  LevelBuffers b = StartLevel(platform, *level_dev, level1, plan.levels[1]);
  patch_dev->Write32(pr::kCtrl, pr::kCtrlStart);
  ASSERT_TRUE(patch_dev->WaitInterrupt(microseconds(100'000))) << "orb_patch did not finish";
  // orb_level must still be running when orb_patch finishes, or the two never overlapped.
  EXPECT_EQ(level_dev->Read32(lr::kCtrl) & lr::kCtrlIdle, 0u) << "no overlap: orb_level already idle";
  patch_dev->Write32(pr::kIsr, pr::kIrqDone);
  EXPECT_EQ(patch_dev->Read32(pr::kStatus), 0u);
  out->SyncForCpu();
  int wrong = 0;
  for (size_t i = 0; i < corners.size(); ++i) {
    wrong += UnpackOrbHarrisRecord(out->data() + 8 * i) != HarrisScore(level0, corners[i].x, corners[i].y);
  }
  EXPECT_EQ(wrong, 0) << "Harris records differ from the golden model";
  FinishAndCheckLevel(*level_dev, b, level1, plan.levels[1]);
}
#endif

}  // namespace
}  // namespace covis::drivers
