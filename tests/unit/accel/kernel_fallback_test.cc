// The one fallback of every kernel, on the twin's loopback top (no kernel IP needed): which path answers, the log
// lines, the fault that switches a kernel to software in every engine sharing the Accelerator, and the twin's
// cycles of a call.
#include "sw/accel/kernel_fallback.h"

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "tests/unit/drivers/fake_board.h"

namespace covis::accel {
namespace {

const KernelSite kSite{"loopback", "the loopback", "loopback_dma", "loopback"};
const KernelSite kOtherKernel{"other", "the other", "loopback_dma", "loopback"};

std::shared_ptr<Accelerator> Twin(bool log = true, OnFault on_fault = OnFault::kFallBack, int max_faults = 1) {
  AccelOptions o;
  o.backend = Backend::kSim;
  o.sim.twin.top = "loopback";
  o.log = log;
  o.on_fault = on_fault;
  o.max_faults = max_faults;
  return Accelerator::Create(o);
}

TEST(KernelFallback, WithoutAnAcceleratorSoftwareAnswersAndSaysWhy) {
  KernelFallback f(nullptr, kSite);
  testing::internal::CaptureStderr();
  EXPECT_EQ(f.Run([](drivers::Platform&) { return 1; }, [] { return 2; }), 2);
  EXPECT_EQ(f.Run([](drivers::Platform&) { return 1; }, [] { return 2; }), 2);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "covis: loopback ran in software (--accel off)\n");
  EXPECT_EQ(f.last_backend(), "software");
  EXPECT_EQ(f.LastRun().backend, "software");
}

TEST(KernelFallback, TheFabricAnswersAndTheFirstCallIsAnnouncedWithItsCycles) {
  if (!TwinAvailable()) GTEST_SKIP() << "built without the twin";
  KernelFallback f(Twin(), kSite);
  testing::internal::CaptureStderr();
  const int got = f.Run(
      [](drivers::Platform& p) {
        auto dma = p.Open("loopback_dma");
        dma->Read32(0);  // one register access: the twin runs some cycles
        return 1;
      },
      [] { return 2; });
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(got, 1);
  EXPECT_EQ(f.last_backend(), "sim");
  EXPECT_GT(f.last_cycles(), 0u);
  EXPECT_DOUBLE_EQ(f.LastRun().clock_hz, 150e6);
  EXPECT_EQ(err.rfind("covis: loopback ran on the sim accelerator (twin: ", 0), 0u) << err;
  EXPECT_NE(err.find(" MHz, transfers included)\n"), std::string::npos) << err;
  testing::internal::CaptureStderr();
  f.Run([](drivers::Platform&) { return 1; }, [] { return 2; });
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

TEST(KernelFallback, AFaultWarnsOnceResetsAndEveryEngineOfThatKernelRunsSoftware) {
  if (!TwinAvailable()) GTEST_SKIP() << "built without the twin";
  auto accelerator = Twin();
  KernelFallback first(accelerator, kSite), second(accelerator, kSite), other(accelerator, kOtherKernel);
  testing::internal::CaptureStderr();
  const int got = first.Run([](drivers::Platform&) -> int { throw DeviceError("no ap_done within 20 ms"); },
                            [] { return 2; });
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(got, 2);
  EXPECT_EQ(err,
            "covis: warning: loopback accelerator failed: no ap_done within 20 ms; PL reset (sim); the loopback runs "
            "in software from now on\n");
  EXPECT_EQ(first.last_reason(), "no ap_done within 20 ms");
  EXPECT_EQ(first.software_reason(), "accelerator failed");
  EXPECT_EQ(accelerator->FaultCount("loopback"), 1);

  int fabric_calls = 0;
  auto count = [&](drivers::Platform&) { return ++fabric_calls; };
  EXPECT_EQ(first.Run(count, [] { return -1; }), -1);
  EXPECT_EQ(first.last_reason(), "");
  EXPECT_EQ(second.Run(count, [] { return -1; }), -1);
  EXPECT_EQ(fabric_calls, 0);
  EXPECT_EQ(other.Run(count, [] { return -1; }), 1);  // another kernel keeps the fabric
}

// The soft reset does not reset the PL, so the first fault also ends the retries.
TEST(KernelFallback, TheSoftResetIsUsedWhenNothingElseResetsAndEndsTheRetries) {
  drivers::test::FakeBoard board;
  board.AddUio(0, "loopback_dma", 0x4001'0000, 0x1'0000);
  AccelOptions o;
  o.backend = Backend::kAuto;
  o.board = board.options();
  o.log = false;
  o.max_faults = 5;
  auto accelerator = Accelerator::Create(o);
  KernelFallback f(accelerator, kSite);
  int soft_resets = 0;
  f.set_soft_reset([&] { ++soft_resets; }, "DMA soft reset");
  EXPECT_EQ(f.Run([](drivers::Platform&) -> int { throw DeviceError("bus error"); }, [] { return 0; }), 0);
  EXPECT_EQ(soft_resets, 1);
  EXPECT_TRUE(accelerator->GaveUp("loopback"));
}

TEST(KernelFallback, BoardAskedForAndAbsentIsADeviceErrorAndNothingRuns) {
  drivers::test::FakeBoard board;  // no devices
  AccelOptions o;
  o.backend = Backend::kBoard;
  o.board = board.options();
  KernelFallback f(Accelerator::Create(o), kSite);
  int runs = 0;
  testing::internal::CaptureStderr();
  try {
    f.Run([&](drivers::Platform&) { return ++runs; }, [&] { return ++runs; });
    FAIL() << "no DeviceError";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("--accel board: no UIO device named 'loopback_dma'"), std::string::npos)
        << e.what();
  }
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
  EXPECT_EQ(runs, 0);
}

TEST(KernelFallback, AFaultUnderAnExplicitBackendIsADeviceErrorAfterTheReset) {
  if (!TwinAvailable()) GTEST_SKIP() << "built without the twin";
  auto accelerator = Twin(true, OnFault::kDefault);
  KernelFallback f(accelerator, kSite);
  int software_runs = 0;
  testing::internal::CaptureStderr();
  try {
    f.Run([](drivers::Platform&) -> int { throw DeviceError("no ap_done within 20 ms"); },
          [&] { return ++software_runs; });
    FAIL() << "no DeviceError";
  } catch (const DeviceError& e) {
    EXPECT_EQ(std::string(e.what()),
              "loopback accelerator failed: no ap_done within 20 ms; PL reset (sim); --accel sim does not fall back "
              "to software (--accel auto or --on-fault fallback does)");
  }
  testing::internal::GetCapturedStderr();
  EXPECT_EQ(software_runs, 0);
  EXPECT_EQ(accelerator->FaultCount("loopback"), 1);
}

TEST(KernelFallback, RetriesTheFabricAfterEachResetUntilMaxFaults) {
  if (!TwinAvailable()) GTEST_SKIP() << "built without the twin";
  auto accelerator = Twin(true, OnFault::kFallBack, 2);
  KernelFallback f(accelerator, kSite);
  auto fault = [](drivers::Platform&) -> int { throw DeviceError("bus error"); };
  auto fine = [](drivers::Platform&) { return 1; };
  auto software = [] { return 2; };
  testing::internal::CaptureStderr();
  EXPECT_EQ(f.Run(fault, software), 2);
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err,
            "covis: warning: loopback accelerator failed: bus error; PL reset (sim); this call runs in software, the "
            "next one on the fabric again (fault 1 of at most 2)\n");
  EXPECT_EQ(f.Run(fine, software), 1);
  EXPECT_EQ(f.last_backend(), "sim");
  testing::internal::CaptureStderr();
  EXPECT_EQ(f.Run(fault, software), 2);
  err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("the loopback runs in software from now on"), std::string::npos) << err;
  EXPECT_EQ(f.Run(fine, software), 2);
  EXPECT_TRUE(accelerator->GaveUp("loopback"));
  const std::vector<KernelUse> uses = accelerator->Uses();
  ASSERT_EQ(uses.size(), 1u);
  EXPECT_EQ(uses[0].fabric_calls, 1);
  EXPECT_EQ(uses[0].software_calls, 3);
  EXPECT_EQ(uses[0].faults, 2);
  EXPECT_EQ(uses[0].Describe(),
            "loopback: sim for 1 call, software for 3 calls; fell back after 2 faults, then software for good (last: "
            "bus error)");
}

TEST(KernelFallback, BoardAskedForAndAbsentSetToFallBackIsTheFirstFault) {
  drivers::test::FakeBoard board;  // no devices
  AccelOptions o;
  o.backend = Backend::kBoard;
  o.on_fault = OnFault::kFallBack;
  o.board = board.options();
  auto accelerator = Accelerator::Create(o);
  KernelFallback f(accelerator, kSite);
  testing::internal::CaptureStderr();
  EXPECT_EQ(f.Run([](drivers::Platform&) { return 1; }, [] { return 2; }), 2);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("warning: loopback accelerator failed: --accel board: no UIO device named 'loopback_dma'"),
            std::string::npos)
      << err;
  EXPECT_EQ(accelerator->FaultCount("loopback"), 1);
}

TEST(KernelFallback, BadInputIsBadOnEveryBackend) {
  if (!TwinAvailable()) GTEST_SKIP() << "built without the twin";
  KernelFallback f(Twin(false), kSite);
  EXPECT_THROW(f.Run([](drivers::Platform&) -> int { throw InputError("empty image"); }, [] { return 2; }),
               InputError);
  EXPECT_EQ(f.accelerator()->FaultCount("loopback"), 0);
}

TEST(KernelFallback, LogOffIsSilent) {
  if (!TwinAvailable()) GTEST_SKIP() << "built without the twin";
  KernelFallback f(Twin(false), kSite);
  testing::internal::CaptureStderr();
  f.Run([](drivers::Platform&) -> int { throw DeviceError("fault"); }, [] { return 0; });
  f.Run([](drivers::Platform&) { return 1; }, [] { return 0; });
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace covis::accel
