// covis::Matcher's "sim" and "board" engines: the matcher driver on the PL twin's "match" top or on the board,
// with software fallback (accelerated_match.h). Compiled into the executable (and into tests that need the
// engines), not into a library, so that the linker keeps the registration (sw/match/engine_registry.h). The
// timeout, reset line, board paths and twin settings come from drivers::DefaultAccelOptions(), which the CLI's
// --accel option installs. covis::Matcher asks for an engine on every train(): the engines share the process's
// accelerator (match_accelerator.h), so the twin is built and the log line printed once per process.
#include "drivers/accel/accel.h"
#include "drivers/match/accelerated_match.h"
#include "drivers/device/errors.h"
#include "sw/match/engine_registry.h"

namespace covis::drivers {
namespace {

std::unique_ptr<match::KnnEngine> CreateSimEngine() {
  AccelOptions o = DefaultAccelOptions();
  o.backend = AccelBackend::kSim;
  o.sim.twin.top = "match";
  return std::make_unique<AcceleratedMatch>(ProcessMatchAccelerator(o));
}

// DeviceError when the board has no matcher, so that the Matcher's auto picks the software engine and says why.
std::unique_ptr<match::KnnEngine> CreateBoardEngine() {
  AccelOptions o = DefaultAccelOptions();
  o.backend = AccelBackend::kBoard;
  const MatchDriverOptions driver;
  if (!UioDevicePresent(o.board, driver.accel_device)) {
    throw DeviceError("no UIO device named '" + driver.accel_device + "' under " + o.board.sysfs_root + "/class/uio");
  }
  return std::make_unique<AcceleratedMatch>(ProcessMatchAccelerator(o, driver));
}

}  // namespace
}  // namespace covis::drivers

COVIS_REGISTER_KNN_ENGINE("sim", covis::drivers::CreateSimEngine);
COVIS_REGISTER_KNN_ENGINE("board", covis::drivers::CreateBoardEngine);
