// The Accelerator without the PL's kernels: backend selection against a fake board tree, the sharing of one
// platform per board / per twin top, the fault state and the reset order.
#include "sw/accel/accelerator.h"

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "tests/unit/drivers/fake_board.h"

namespace covis::accel {
namespace {

const KernelSite kLoopback{"loopback", "the loopback", "loopback_dma", "loopback"};
const KernelSite kOther{"other", "the other", "loopback_dma", "loopback"};

AccelOptions On(Backend backend, const drivers::test::FakeBoard& board) {
  AccelOptions o;
  o.backend = backend;
  o.board = board.options();
  o.sim.twin.top = "loopback";
  return o;
}

TEST(Accelerator, OffRunsSoftware) {
  drivers::test::FakeBoard board;
  auto a = Accelerator::Create(On(Backend::kOff, board));
  std::string why;
  EXPECT_EQ(a->PlatformFor(kLoopback, &why), nullptr);
  EXPECT_EQ(why, "--accel off");
}

TEST(Accelerator, AutoWithoutTheDeviceRunsSoftwareAndSaysWhich) {
  drivers::test::FakeBoard board;
  auto a = Accelerator::Create(On(Backend::kAuto, board));
  std::string why;
  EXPECT_EQ(a->PlatformFor(kLoopback, &why), nullptr);
  EXPECT_NE(why.find("no UIO device 'loopback_dma'"), std::string::npos) << why;
}

TEST(Accelerator, BoardWithoutTheDeviceIsADeviceError) {
  drivers::test::FakeBoard board;
  auto a = Accelerator::Create(On(Backend::kBoard, board));
  std::string why;
  EXPECT_THROW(a->PlatformFor(kLoopback, &why), DeviceError);
}

TEST(Accelerator, AutoFindsTheBoardAndEveryKernelSharesItsOnePlatform) {
  drivers::test::FakeBoard board;
  board.AddUio(0, "loopback_dma", 0x4001'0000, 0x1'0000);
  auto a = Accelerator::Create(On(Backend::kAuto, board));
  std::string why;
  drivers::Platform* first = a->PlatformFor(kLoopback, &why);
  ASSERT_NE(first, nullptr) << why;
  EXPECT_EQ(first->name(), "board");
  EXPECT_EQ(a->PlatformFor(kOther, &why), first);
  EXPECT_EQ(a->OpenedPlatform(kLoopback), first);
}

TEST(Accelerator, TheTwinIsOnePlatformPerTop) {
  if (!TwinAvailable()) GTEST_SKIP() << "built without the twin";
  drivers::test::FakeBoard board;
  auto a = Accelerator::Create(On(Backend::kSim, board));
  std::string why;
  drivers::Platform* first = a->PlatformFor(kLoopback, &why);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->name(), "sim");
  EXPECT_EQ(a->PlatformFor(kOther, &why), first);
}

TEST(Accelerator, AFaultedKernelRunsSoftwareTheOthersDoNot) {
  drivers::test::FakeBoard board;
  board.AddUio(0, "loopback_dma", 0x4001'0000, 0x1'0000);
  auto a = Accelerator::Create(On(Backend::kAuto, board));
  a->MarkFaulted("loopback");
  EXPECT_TRUE(a->Faulted("loopback"));
  EXPECT_EQ(a->FaultCount("loopback"), 1);
  EXPECT_FALSE(a->Faulted("other"));
  std::string why;
  EXPECT_EQ(a->PlatformFor(kLoopback, &why), nullptr);
  EXPECT_EQ(why, "accelerator failed");
  EXPECT_NE(a->PlatformFor(kOther, &why), nullptr);
}

TEST(Accelerator, ResetAfterFaultPrefersTheResetLineThenThePlatformThenTheSoftReset) {
  drivers::test::FakeBoard board;
  board.AddUio(0, "loopback_dma", 0x4001'0000, 0x1'0000);
  int line_pulses = 0, soft_resets = 0;
  AccelOptions o = On(Backend::kAuto, board);
  o.reset_line = [&] { return ++line_pulses > 0; };
  auto with_line = Accelerator::Create(o);
  EXPECT_EQ(with_line->ResetAfterFault(nullptr, [&] { ++soft_resets; }, "soft"), "PL reset through the reset line");
  EXPECT_EQ(line_pulses, 1);
  EXPECT_EQ(soft_resets, 0);

  auto without = Accelerator::Create(On(Backend::kAuto, board));
  std::string why;
  drivers::Platform* p = without->PlatformFor(kLoopback, &why);  // the board cannot reset the PL itself
  EXPECT_EQ(without->ResetAfterFault(p, [&] { ++soft_resets; }, "DMA soft reset"), "DMA soft reset");
  EXPECT_EQ(soft_resets, 1);
  EXPECT_EQ(without->ResetAfterFault(p, nullptr, "none"), "no reset");
  EXPECT_EQ(without->ResetAfterFault(p, [] { throw DeviceError("bus error"); }, "DMA soft reset"),
            "DMA soft reset failed too: bus error");
}

TEST(Accelerator, TheTwinResetsItself) {
  if (!TwinAvailable()) GTEST_SKIP() << "built without the twin";
  drivers::test::FakeBoard board;
  auto a = Accelerator::Create(On(Backend::kSim, board));
  std::string why;
  drivers::Platform* p = a->PlatformFor(kLoopback, &why);
  EXPECT_EQ(a->ResetAfterFault(p, nullptr, "none"), "PL reset (sim)");
}

TEST(Accelerator, OpenPlatformGivesTheCallerItsOwn) {
  drivers::test::FakeBoard board;
  std::string why;
  EXPECT_EQ(OpenPlatform(On(Backend::kOff, board), "loopback_dma", "loopback", &why), nullptr);
  EXPECT_THROW(OpenPlatform(On(Backend::kBoard, board), "loopback_dma", "loopback", &why), DeviceError);
  if (TwinAvailable()) {
    auto twin = OpenPlatform(On(Backend::kSim, board), "loopback_dma", "loopback", &why);
    ASSERT_NE(twin, nullptr);
    EXPECT_EQ(twin->name(), "sim");
  }
}

}  // namespace
}  // namespace covis::accel
