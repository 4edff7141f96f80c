// Backend selection and the fallback policy of the accelerated FAST API, without the twin: software paths, a
// missing board, a board whose registers are not a FAST IP (fake tree).
#include "drivers/accel/accel.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "drivers/fast/accelerated_fast.h"
#include "sw/core/error.h"
#include "tests/unit/drivers/fake_board.h"

namespace covis::drivers {
namespace {

cv::Mat Pattern() {
  cv::Mat m(40, 50, CV_8UC1, cv::Scalar(10));
  cv::rectangle(m, cv::Rect(10, 10, 20, 15), cv::Scalar(200), cv::FILLED);
  return m;
}

TEST(Accel, ParsesTheFourBackends) {
  for (const char* name : {"auto", "board", "sim", "off"}) EXPECT_EQ(AccelBackendName(ParseAccelBackend(name)), std::string(name));
  try {
    ParseAccelBackend("fpga");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("auto, board, sim, off"), std::string::npos);
  }
}

TEST(Accel, AutoWithoutABoardRunsSoftwareAndSaysSoOnce) {
  test::FakeBoard board;  // empty: no UIO devices
  AccelOptions o;
  o.board = board.options();
  testing::internal::CaptureStderr();
  AcceleratedFast fast(o);
  const cv::Mat image = Pattern();
  EXPECT_EQ(fast.Detect(image, FastOptions{20}), DetectFast9(image, FastOptions{20}));
  EXPECT_EQ(fast.Detect(image, FastOptions{20}), DetectFast9(image, FastOptions{20}));
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(fast.last_backend(), "software");
  EXPECT_NE(log.find("FAST ran in software (no UIO device 'fast_accel'"), std::string::npos) << log;
  EXPECT_EQ(log.find("ran in software", log.find("ran in software") + 1), std::string::npos) << "logged twice: " << log;
}

TEST(Accel, OffNeverTouchesAnything) {
  AccelOptions o;
  o.backend = AccelBackend::kOff;
  o.board.sysfs_root = "/nonexistent";
  o.log = false;
  AcceleratedFast fast(o);
  EXPECT_EQ(fast.Detect(Pattern(), FastOptions{20}), DetectFast9(Pattern(), FastOptions{20}));
  EXPECT_EQ(fast.platform(), nullptr);
}

TEST(Accel, ExplicitBoardThatIsAbsentWarnsAndFallsBack) {
  test::FakeBoard board;
  AccelOptions o;
  o.backend = AccelBackend::kBoard;
  o.board = board.options();
  testing::internal::CaptureStderr();
  AcceleratedFast fast(o);
  EXPECT_EQ(fast.Detect(Pattern(), FastOptions{20}), DetectFast9(Pattern(), FastOptions{20}));
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_NE(log.find("warning: FAST accelerator failed: --accel board: no UIO device named 'fast_accel'"),
            std::string::npos)
      << log;
}

TEST(Accel, BoardWithForeignRegistersIsRefusedAndResetLineUsed) {
  // fast_accel exists but its ID register reads 0 (regular file): the driver refuses it, the reset line is pulsed.
  test::FakeBoard board;
  board.AddUio(0, "fast_accel", 0x4000'0000, 0x1'0000);
  board.AddUio(1, "fast_dma", 0x4001'0000, 0x1'0000);
  board.AddUio(2, "fast_framer", 0x4002'0000, 0x1'0000);
  board.AddUdmabuf(0x1F00'0000, 1 << 20);
  AccelOptions o;
  o.board = board.options();
  int resets = 0;
  o.reset_line = [&] { return ++resets > 0; };
  testing::internal::CaptureStderr();
  AcceleratedFast fast(o);
  EXPECT_EQ(fast.Detect(Pattern(), FastOptions{20}), DetectFast9(Pattern(), FastOptions{20}));
  const std::string log = testing::internal::GetCapturedStderr();
  EXPECT_EQ(resets, 1);
  EXPECT_NE(log.find("ID register reads 0x00000000, expected 0x46415354"), std::string::npos) << log;
  EXPECT_NE(log.find("PL reset through the reset line"), std::string::npos) << log;
  EXPECT_EQ(fast.last_backend(), "software");
}

TEST(Accel, OptionsAreChecked) {
  AccelOptions o;
  o.timeout = std::chrono::microseconds(0);
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
}  // namespace covis::drivers
