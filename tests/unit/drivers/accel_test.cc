// Backend selection and the fallback policy of FastDetector, without the twin: software paths, a missing board, a
// board whose registers are not a FAST IP (fake tree), two engines sharing one accelerator's fault state.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "sw/accel/accelerator.h"
#include "sw/core/error.h"
#include "sw/fast/fast_accel_engine.h"
#include "sw/fast/fast_detector.h"
#include "tests/unit/drivers/fake_board.h"

namespace covis::drivers {
namespace {

std::unique_ptr<FastDetector> Fast(const accel::AccelOptions& accel) {
  FastDetectorOptions options;
  options.accel = accel;
  return FastDetector::Create(options);
}

cv::Mat Pattern() {
  cv::Mat m(40, 50, CV_8UC1, cv::Scalar(10));
  cv::rectangle(m, cv::Rect(10, 10, 20, 15), cv::Scalar(200), cv::FILLED);
  return m;
}

TEST(Accel, AutoWithoutABoardRunsSoftwareAndSaysSoOnce) {
  test::FakeBoard board;  // empty: no UIO devices
  accel::AccelOptions o;
  o.board = board.options();
  testing::internal::CaptureStderr();
  const auto fast = Fast(o);
  const cv::Mat image = Pattern();
  EXPECT_EQ(fast->Detect(image), DetectFast9(image, FastOptions{20}));
  EXPECT_EQ(fast->Detect(image), DetectFast9(image, FastOptions{20}));
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(fast->last_run().backend, "software");
  EXPECT_NE(log.find("FAST ran in software (no UIO device 'fast_accel'"), std::string::npos) << log;
  EXPECT_EQ(log.find("ran in software", log.find("ran in software") + 1), std::string::npos) << "logged twice: " << log;
}

TEST(Accel, OffNeverTouchesAnything) {
  accel::AccelOptions o;
  o.backend = accel::Backend::kOff;
  o.board.sysfs_root = "/nonexistent";
  o.log = false;
  const auto accelerator = accel::Accelerator::Create(o);
  const auto fast = FastDetector::Create(FastDetectorOptions{}, accelerator);
  EXPECT_EQ(fast->Detect(Pattern()), DetectFast9(Pattern(), FastOptions{20}));
  EXPECT_EQ(fast->last_run().backend, "software");
  EXPECT_EQ(accelerator->OpenedPlatform(FastKernelSite()), nullptr);
}

TEST(Accel, ExplicitBoardThatIsAbsentIsADeviceError) {
  test::FakeBoard board;
  accel::AccelOptions o;
  o.backend = accel::Backend::kBoard;
  o.board = board.options();
  const auto fast = Fast(o);
  try {
    fast->Detect(Pattern());
    FAIL() << "no DeviceError";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("--accel board: no UIO device named 'fast_accel'"), std::string::npos)
        << e.what();
  }
}

TEST(Accel, ExplicitBoardThatIsAbsentSetToFallBackWarnsAndRunsInSoftware) {
  test::FakeBoard board;
  accel::AccelOptions o;
  o.backend = accel::Backend::kBoard;
  o.on_fault = accel::OnFault::kFallBack;
  o.board = board.options();
  testing::internal::CaptureStderr();
  const auto fast = Fast(o);
  EXPECT_EQ(fast->Detect(Pattern()), DetectFast9(Pattern(), FastOptions{20}));
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("warning: FAST accelerator failed: --accel board: no UIO device named 'fast_accel'"), std::string::npos)
      << log;
  EXPECT_EQ(fast->last_run().backend, "software");
}

// The board's devices, with a fast_accel whose ID register reads 0 (a regular file).
void AddForeignFastIp(test::FakeBoard& board) {
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  board.AddUio(1, "fast_dma", 0x4001'0000, 0x1'0000);
  board.AddUio(2, "fast_framer", 0x4002'0000, 0x1'0000);
  board.AddUdmabuf(0x1F00'0000, 1 << 20);
}

TEST(Accel, BoardWithForeignRegistersIsRefusedAndResetLineUsed) {
  // fast_accel exists but its ID register reads 0: the driver refuses it, the reset line is pulsed.
  test::FakeBoard board;
  AddForeignFastIp(board);
  accel::AccelOptions o;
  o.board = board.options();
  int resets = 0;
  o.reset_line = [&] { return ++resets > 0; };
  testing::internal::CaptureStderr();
  const auto fast = Fast(o);
  EXPECT_EQ(fast->Detect(Pattern()), DetectFast9(Pattern(), FastOptions{20}));
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(resets, 1);
  EXPECT_NE(log.find("ID register reads 0x00000000, expected 0x46415354"), std::string::npos) << log;
  EXPECT_NE(log.find("PL reset through the reset line"), std::string::npos) << log;
  EXPECT_EQ(fast->last_run().backend, "software");
  EXPECT_NE(fast->last_fallback_reason().find("ID register reads"), std::string::npos) << fast->last_fallback_reason();
}

// Two FAST engines of one accelerator: the refused IP is refused once, with one warning and one reset, and the
// second engine runs in software without touching the board.
TEST(Accel, EnginesOfOneAcceleratorShareTheFaultAndTheBoard) {
  test::FakeBoard board;
  AddForeignFastIp(board);
  accel::AccelOptions o;
  o.board = board.options();
  int resets = 0;
  o.reset_line = [&] { return ++resets > 0; };
  const auto accelerator = accel::Accelerator::Create(o);
  const auto first = FastDetector::Create(FastDetectorOptions{}, accelerator);
  const auto second = FastDetector::Create(FastDetectorOptions{}, accelerator);
  testing::internal::CaptureStderr();
  EXPECT_EQ(first->Detect(Pattern()), DetectFast9(Pattern(), FastOptions{20}));
  drivers::Platform* board_platform = accelerator->OpenedPlatform(FastKernelSite());
  EXPECT_NE(board_platform, nullptr);
  EXPECT_EQ(second->Detect(Pattern()), DetectFast9(Pattern(), FastOptions{20}));
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(resets, 1);
  EXPECT_EQ(accelerator->FaultCount("FAST"), 1);
  EXPECT_NE(log.find("warning: FAST accelerator failed"), std::string::npos) << log;
  EXPECT_EQ(log.find("warning:", log.find("warning:") + 1), std::string::npos) << "warned twice: " << log;
  EXPECT_NE(log.find("FAST ran in software (accelerator failed)"), std::string::npos) << log;
  EXPECT_EQ(second->last_run().backend, "software");
  EXPECT_EQ(accelerator->OpenedPlatform(FastKernelSite()), board_platform);  // one board platform, still open
}

TEST(Accel, FastDetectorOptionsAreChecked) {
  FastDetectorOptions o;
  o.fast.threshold = 256;
  EXPECT_THROW(o.Check(), InputError);
  EXPECT_THROW(FastDetector::Create(o), InputError);
  o.fast.threshold = -1;
  EXPECT_THROW(FastDetector::Create(o), InputError);
  o = FastDetectorOptions{};
  EXPECT_EQ(o.fast.threshold, FastOptions{}.threshold);
  o.accel.timeout = std::chrono::microseconds(0);
  EXPECT_THROW(o.Check(), InputError);
  EXPECT_THROW(FastDetector::Create(o), InputError);
}

TEST(Accel, OptionsAreChecked) {
  accel::AccelOptions o;
  o.timeout = std::chrono::microseconds(0);
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
}  // namespace covis::drivers
