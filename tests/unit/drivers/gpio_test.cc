#include "drivers/gpio/gpio.h"

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis::drivers::gpio {
namespace {

using namespace std::chrono_literals;

TEST(Gpio, ResetLinePulsesActiveLow) {
  FakeChip chip;
  ResetLineOptions o;
  o.chip = "fake";
  o.line = 54;
  o.pulse = 1us;
  o.settle = 0us;
  ResetLine reset(chip.RequestOutput(o.line, o.active_low, false, "test"), o);
  reset.Pulse();
  // Released (high) at request, asserted (low), released (high).
  ASSERT_EQ(chip.writes().size(), 3u);
  EXPECT_TRUE(chip.writes()[0].value);
  EXPECT_FALSE(chip.writes()[1].value);
  EXPECT_TRUE(chip.writes()[2].value);
  EXPECT_EQ(chip.writes()[1].offset, 54u);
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
