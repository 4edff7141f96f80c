#include "drivers/accel/accel_fallback.h"

#include <gtest/gtest.h>

namespace covis::drivers {
namespace {

AccelOptions Quiet(bool log) {
  AccelOptions o;
  o.backend = AccelBackend::kOff;
  o.log = log;
  return o;
}

TEST(AccelFallback, AnnouncesOnlyTheFirstCall) {
  AccelFallback f(Quiet(true), "FAST", "FAST");
  testing::internal::CaptureStderr();
  f.AnnounceAccelerated("sim", 1500, 150e6);
  f.AnnounceAccelerated("sim", 3000, 150e6);
  f.AnnounceSoftware();
  EXPECT_EQ(testing::internal::GetCapturedStderr(),
            "covis: FAST ran on the sim accelerator (twin: 1500 cycles = 0.010000 ms simulated fabric time at 150 MHz, "
            "transfers included)\n");
}

TEST(AccelFallback, BoardRunsHaveNoFabricTime) {
  AccelFallback f(Quiet(true), "ORB", "ORB");
  testing::internal::CaptureStderr();
  f.AnnounceAccelerated("board", 0, 0.0);
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "covis: ORB ran on the board accelerator\n");
}

TEST(AccelFallback, SoftwareSaysWhy) {
  AccelFallback f(Quiet(true), "matcher", "the matcher");
  *f.mutable_software_reason() = "--accel off";
  testing::internal::CaptureStderr();
  f.AnnounceSoftware();
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "covis: matcher ran in software (--accel off)\n");
}

TEST(AccelFallback, AFaultWarnsOnceResetsAndSwitchesToSoftware) {
  AccelFallback f(Quiet(true), "matcher", "the matcher");
  int soft_resets = 0;
  f.BeginCall();
  testing::internal::CaptureStderr();
  f.Fail(nullptr, [&] { ++soft_resets; }, "DMA soft reset", "no ap_done within 20 ms");
  f.AnnounceSoftware();  // the warning already said which runs
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(soft_resets, 1);
  EXPECT_EQ(err.rfind("covis: warning: matcher accelerator failed: no ap_done within 20 ms; ", 0), 0u) << err;
  EXPECT_NE(err.find("; the matcher runs in software from now on\n"), std::string::npos) << err;
  EXPECT_EQ(err.find("ran in software"), std::string::npos) << err;
  EXPECT_EQ(f.last_reason(), "no ap_done within 20 ms");
  EXPECT_EQ(f.software_reason(), "accelerator failed");
  f.BeginCall();
  EXPECT_EQ(f.last_reason(), "");
}

TEST(AccelFallback, LogOffIsSilent) {
  AccelFallback f(Quiet(false), "FAST", "FAST");
  testing::internal::CaptureStderr();
  f.AnnounceSoftware();
  f.Fail(nullptr, nullptr, "none", "fault");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace covis::drivers
