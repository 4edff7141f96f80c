#include "sw/accel/accel_options.h"

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis::accel {
namespace {

TEST(AccelOptions, ParsesTheFourBackends) {
  for (const char* name : {"auto", "board", "sim", "off"}) EXPECT_EQ(BackendName(ParseBackend(name)), std::string(name));
  try {
    ParseBackend("fpga");
    FAIL() << "fpga was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("auto, board, sim, off"), std::string::npos) << e.what();
  }
}

TEST(AccelOptions, CheckNamesTheBadField) {
  AccelOptions o;
  o.timeout = std::chrono::microseconds(0);
  EXPECT_THROW(o.Check(), InputError);
  // The twin's own fields are checked in a build that has it (without it --accel sim is refused first, see below).
  if (!TwinAvailable()) return;
  o = AccelOptions{};
  o.backend = Backend::kSim;
  o.sim.twin.clock_hz = 1.0;
  try {
    o.Check();
    FAIL() << "a 1 Hz twin clock was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("clock"), std::string::npos) << e.what();
  }
}

TEST(AccelOptions, SimIsAnErrorOnlyInABuildWithoutTheTwin) {
  AccelOptions o;
  o.backend = Backend::kSim;
  if (TwinAvailable()) {
    EXPECT_NO_THROW(o.Check());
  } else {
    EXPECT_THROW(o.Check(), InputError);
  }
}

}  // namespace
}  // namespace covis::accel
