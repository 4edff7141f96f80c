#include "sw/cli/accel_option.h"

#include <gtest/gtest.h>

#include "sw/accel/accel_options.h"
#include "sw/core/error.h"

namespace covis::cli {
namespace {

using accel::AccelOptions;
using accel::Backend;
using accel::TwinAvailable;

Args Parse(const std::vector<std::string>& argv) {
  return Args(argv, WithSearchOption(WithAccelOptions({"--image"})), {});
}

Backend BackendOf(const std::vector<std::string>& argv) { return AccelFrom(Parse(argv)).backend; }

// --accel sim selects the twin, or is refused by a build without it (COVIS_WITH_TWIN=OFF, the board's build).
void ExpectSim(const std::vector<std::string>& argv) {
  if (accel::TwinAvailable()) {
    EXPECT_EQ(BackendOf(argv), Backend::kSim);
  } else {
    try {
      BackendOf(argv);
      FAIL() << "a build without the twin accepted the sim backend";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("without the Verilator twin"), std::string::npos) << e.what();
    }
  }
}

TEST(AccelOptionTest, AccelValuesAndDefault) {
  EXPECT_EQ(BackendOf({}), Backend::kAuto);
  EXPECT_EQ(BackendOf({"--accel", "board"}), Backend::kBoard);
  ExpectSim({"--accel=sim"});
  EXPECT_EQ(BackendOf({"--accel", "off"}), Backend::kOff);
  EXPECT_THROW(BackendOf({"--accel", "gpu"}), InputError);
}

TEST(AccelOptionTest, BackendIsAnAlias) {
  ExpectSim({"--backend", "sim"});
  EXPECT_EQ(BackendOf({"--backend", "auto"}), Backend::kAuto);
  for (const char* software : {"off", "sw", "bf", "flann"}) {
    EXPECT_EQ(BackendOf({"--backend", software}), Backend::kOff) << software;
  }
  // Agreeing spellings are fine, disagreeing ones are an error naming both.
  EXPECT_EQ(BackendOf({"--accel", "off", "--backend", "sw"}), Backend::kOff);
  try {
    BackendOf({"--accel", "sim", "--backend", "bf"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--accel sim"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--backend bf"), std::string::npos) << e.what();
  }
  try {
    BackendOf({"--backend", "rtl"});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'rtl'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("covis cosim"), std::string::npos) << e.what();
  }
}

TEST(AccelOptionTest, OnFaultAndMaxFaults) {
  EXPECT_TRUE(AccelFrom(Parse({})).FallsBack());                      // auto
  EXPECT_FALSE(AccelFrom(Parse({"--accel", "board"})).FallsBack());
  EXPECT_TRUE(AccelFrom(Parse({"--accel", "board", "--on-fault", "fallback"})).FallsBack());
  EXPECT_FALSE(AccelFrom(Parse({"--on-fault", "fail"})).FallsBack());
  EXPECT_EQ(AccelFrom(Parse({"--max-faults", "7"})).max_faults, 7);
  EXPECT_EQ(AccelFrom(Parse({})).max_faults, 1);
  EXPECT_THROW(AccelFrom(Parse({"--max-faults", "0"})), InputError);
  EXPECT_THROW(AccelFrom(Parse({"--accel", "board", "--max-faults", "3"})), InputError);  // board does not fall back
  EXPECT_THROW(AccelFrom(Parse({"--on-fault", "sometimes"})), InputError);
}

TEST(AccelOptionTest, TwinFaultsNeedTheTwin) {
  if (!TwinAvailable()) GTEST_SKIP() << "built without the twin";
  const AccelOptions o = AccelFrom(Parse({"--accel", "sim", "--twin-faults", "0.003", "--twin-fault-seed", "9"}));
  EXPECT_DOUBLE_EQ(o.sim.twin.ddr.fault_slverr, 0.001);
  EXPECT_DOUBLE_EQ(o.sim.twin.ddr.fault_decerr, 0.001);
  EXPECT_DOUBLE_EQ(o.sim.twin.ddr.fault_hang, 0.001);
  EXPECT_EQ(o.sim.twin.ddr.fault_seed, 9u);
  EXPECT_THROW(AccelFrom(Parse({"--twin-faults", "0.001"})), InputError);  // auto: no twin to inject into
  EXPECT_THROW(AccelFrom(Parse({"--accel", "sim", "--twin-faults", "0.9"})), InputError);
}

TEST(AccelOptionTest, SoftwareSearch) {
  EXPECT_EQ(SoftwareSearchFrom(Parse({})), "bf");
  EXPECT_EQ(SoftwareSearchFrom(Parse({"--search", "flann"})), "flann");
  EXPECT_EQ(SoftwareSearchFrom(Parse({"--backend", "flann"})), "flann");
  EXPECT_EQ(SoftwareSearchFrom(Parse({"--backend", "bf", "--search", "bf"})), "bf");
  EXPECT_EQ(SoftwareSearchFrom(Parse({"--accel", "sim", "--search", "flann"})), "flann");
  EXPECT_THROW(SoftwareSearchFrom(Parse({"--backend", "bf", "--search", "flann"})), InputError);
  EXPECT_THROW(SoftwareSearchFrom(Parse({"--search", "kdtree"})), InputError);
}

TEST(AccelOptionTest, KernelBackendNames) {
  const Args off = Parse({"--backend", "flann"});
  const accel::AccelOptions a = AccelFrom(off);
  EXPECT_EQ(KernelBackendName(a, SoftwareSearchFrom(off)), "flann");
  EXPECT_EQ(KernelBackendName(a, "sw"), "sw");
  if (accel::TwinAvailable()) {
    EXPECT_EQ(KernelBackendName(AccelFrom(Parse({"--accel", "sim"})), "sw"), "sim");
  }
  EXPECT_EQ(KernelBackendName(AccelFrom(Parse({})), "bf"), "auto");
  EXPECT_EQ(KernelBackendName(AccelFrom(Parse({"--backend", "board"})), "bf"), "board");
}

TEST(AccelOptionTest, TimeoutRootAndResetLine) {
  const accel::AccelOptions o =
      AccelFrom(Parse({"--accel-timeout-ms", "750", "--uio-root", "/tmp/fake", "--reset-gpio", "gpiochip0:54"}));
  EXPECT_EQ(o.timeout, std::chrono::milliseconds(750));
  EXPECT_EQ(o.board.sysfs_root, "/tmp/fake/sys");
  EXPECT_EQ(o.board.dev_root, "/tmp/fake/dev");
  EXPECT_TRUE(static_cast<bool>(o.reset_line));
  EXPECT_FALSE(o.board.use_devmem);
  EXPECT_TRUE(AccelFrom(Parse({"--uio-map", "devmem"})).board.use_devmem);
  EXPECT_THROW(AccelFrom(Parse({"--uio-map", "mmap"})), InputError);
  EXPECT_THROW(AccelFrom(Parse({"--accel-timeout-ms", "0"})), InputError);
  EXPECT_THROW(AccelFrom(Parse({"--accel-timeout-ms", "ten"})), InputError);
  EXPECT_THROW(AccelFrom(Parse({"--reset-gpio", "54"})), InputError);
  EXPECT_THROW(AccelFrom(Parse({"--reset-gpio", "gpiochip0:x"})), InputError);
  EXPECT_THROW(AccelFrom(Parse({"--uio-root="})), InputError);
}

TEST(AccelOptionTest, ParsingLeavesNoProcessDefaultBehind) {
  // off rather than sim: a non-default backend every build has.
  const accel::AccelOptions first = AccelFrom(Parse({"--accel", "off", "--accel-timeout-ms", "1234"}));
  EXPECT_EQ(first.backend, Backend::kOff);
  EXPECT_EQ(first.timeout, std::chrono::milliseconds(1234));
  const accel::AccelOptions second = AccelFrom(Parse({}));
  EXPECT_EQ(second.backend, Backend::kAuto);
  EXPECT_EQ(second.timeout, std::chrono::milliseconds(200));
}

TEST(AccelOptionTest, SearchIsOnlyAcceptedWhereAsked) {
  EXPECT_THROW(Args({"--search", "bf"}, WithAccelOptions({}), {}), InputError);
  EXPECT_NO_THROW(Args({"--backend", "sim"}, WithAccelOptions({}), {}));
}

TEST(AccelOptionTest, UsageNamesEveryOption) {
  const std::string usage = std::string(AccelUsage()) + SearchUsage();
  for (const char* name : {"--accel auto|board|sim|off", "--backend", "--accel-timeout-ms", "--reset-gpio",
                           "--uio-root", "--uio-map uio|devmem", "--search bf|flann"}) {
    EXPECT_NE(usage.find(name), std::string::npos) << name;
  }
}

}  // namespace
}  // namespace covis::cli
