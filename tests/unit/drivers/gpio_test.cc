#include "drivers/gpio/gpio.h"

#include <gtest/gtest.h>

#include <stdexcept>

#include "sw/core/error.h"

namespace covis::drivers::gpio {
namespace {

using namespace std::chrono_literals;

TEST(Gpio, ResetLinePulsesActiveLow) {
  auto chip = std::make_unique<FakeChip>();
  const auto log = chip->log();
  ResetLineOptions o;
  o.chip = "fake";
  o.line = 54;
  o.active_low = true;
  o.pulse = 1us;
  o.settle = 0us;
  ResetLine reset(std::move(chip), o);
  reset.Pulse();
  // Released (high) at request, asserted (low), released (high).
  ASSERT_EQ(log->writes.size(), 3u);
  EXPECT_TRUE(log->writes[0].value);
  EXPECT_FALSE(log->writes[1].value);
  EXPECT_TRUE(log->writes[2].value);
  EXPECT_EQ(log->writes[1].offset, 54u);
}

TEST(Gpio, BoardResetLineKeepsItsChipOpenForTheLinesLifetime) {
  // OpenResetLine opens the chip itself; with libgpiod 1.6 closing the chip frees the line, so the reset line
  // must keep its chip until the line is released. The fake's lines die with their chip as libgpiod's do.
  auto log = std::make_shared<FakeChip::Log>();
  ResetLineOptions o;
  o.chip = "fake";
  o.line = 54;
  o.pulse = 1us;
  o.settle = 0us;
  auto reset = OpenResetLine(o, [&](const std::string&) { return std::make_unique<FakeChip>(64, log); });
  EXPECT_NO_THROW(reset->Pulse());
  EXPECT_NO_THROW(reset->Pulse());
  reset.reset();
  EXPECT_EQ(log->uses_after_close, 0u) << "the line was used or released after its chip was closed";
  ASSERT_EQ(log->writes.size(), 5u);  // deasserted at request, then two pulses
  for (size_t i = 0; i < log->writes.size(); ++i) {
    EXPECT_EQ(log->writes[i].offset, 54u);
    EXPECT_EQ(log->writes[i].value, i % 2 == 1) << "write " << i;  // the default reset is active high
  }
}

TEST(Gpio, FakeLinesDieWithTheirChip) {
  auto chip = std::make_unique<FakeChip>();
  const auto log = chip->log();
  auto out = chip->RequestOutput(1, false, false, "test");
  auto done = chip->RequestRisingEdge(2, "test");
  chip.reset();
  EXPECT_THROW(out->Set(true), std::logic_error);
  EXPECT_THROW(done->WaitRisingEdge(0us), std::logic_error);
  out.reset();
  done.reset();
  EXPECT_EQ(log->uses_after_close, 4u);  // two uses, two releases
  EXPECT_EQ(log->writes.size(), 1u);     // only the level at request
}

TEST(Gpio, DoneLineWaitsWithTimeout) {
  FakeChip chip;
  auto done = chip.RequestRisingEdge(3, "test");
  EXPECT_FALSE(done->WaitRisingEdge(1ms));
  chip.Raise(3);
  EXPECT_TRUE(done->WaitRisingEdge(1ms));
  EXPECT_FALSE(done->WaitRisingEdge(1ms));
  EXPECT_THROW(chip.RequestOutput(3, false, false, "busy"), DeviceError);
  EXPECT_THROW(chip.RequestOutput(99, false, false, "missing"), DeviceError);
}

TEST(Gpio, RealBackendWithoutAChipIsAClearError) {
  // This machine has no GPIO chips (no gpio-sim / gpio-mockup): the libgpiod backend must say so by name.
  for (const std::string name : {"gpiochip0", "/dev/gpiochip7", "no-such-label"}) {
    try {
      OpenChip(name);
      GTEST_SKIP() << "a GPIO chip '" << name << "' exists here; the error path cannot be exercised";
    } catch (const DeviceError& e) {
      EXPECT_NE(std::string(e.what()).find("no GPIO chip '" + name + "'"), std::string::npos) << e.what();
    }
  }
  ResetLineOptions o;
  o.chip = "gpiochip0";
  try {
    OpenResetLine(o);
    GTEST_SKIP() << "gpiochip0 exists here";
  } catch (const DeviceError& e) {
    EXPECT_NE(std::string(e.what()).find("gpiochip0"), std::string::npos);
  }
}

TEST(Gpio, OptionsAreChecked) {
  ResetLineOptions o;
  EXPECT_THROW(o.Check(), InputError);  // no chip
  o.chip = "gpiochip0";
  o.pulse = 0us;
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
}  // namespace covis::drivers::gpio
