#pragma once
// Backend selection shared by every accelerated API (FAST now, ORB and the matcher as they land):
//   auto  - the board when its accelerator is present under /sys/class/uio, otherwise software;
//   board - the board (DeviceError when it is absent: the caller falls back with a warning);
//   sim   - the Verilator twin of the PL (cycle counts, fabric time);
//   off   - software only.
// The CLI spells it --accel auto|board|sim|off (sw/cli/accel_option.h).

#include <chrono>
#include <functional>
#include <memory>
#include <string>

#include "drivers/device/device.h"
#include "drivers/device/uio_platform.h"
#include "sim/device/sim_platform.h"

namespace covis::drivers {

using sim::SimOptions;
using sim::SimPlatform;

enum class AccelBackend { kAuto, kBoard, kSim, kOff };

// "auto", "board", "sim", "off"; InputError listing the choices otherwise.
AccelBackend ParseAccelBackend(const std::string& text);
const char* AccelBackendName(AccelBackend backend);

struct AccelOptions {
  AccelBackend backend = AccelBackend::kAuto;
  UioOptions board;
  SimOptions sim;
  // Optional hardware reset of the PL (e.g. a GPIO line wired to the IPs' reset, gpio/gpio_reset.h). Called after a
  // device fault; returns false when it could not reset. Without it the platform's own reset, then the IPs' soft
  // resets are used.
  std::function<bool()> reset_line;
  std::chrono::microseconds timeout{200'000};  // per accelerator call (board: wall time; twin: fabric time)
  bool log = true;                             // the one line saying which backend ran, and fault warnings

  void Check() const;
};

// The platform `options` selects for an accelerator whose control device is named `device_name`; nullptr means
// software. `why` receives a short reason for the log line ("no UIO device fast_accel", ...). DeviceError when
// board was asked for explicitly and cannot be opened.
std::unique_ptr<Platform> OpenAccelPlatform(const AccelOptions& options, const std::string& device_name,
                                            std::string* why);

// The options for accelerated engines created behind an API that cannot take AccelOptions (covis::Matcher's
// engine registry, covis::Orb's backends: sw/ does not link drivers/). Their backend choice comes from that API's
// own option; the timeout, reset line, board paths and twin settings come from here. The CLI installs the parsed
// --accel options (sw/cli/accel_option.h); a program or test may install its own. Thread-safe; a copy is returned.
void SetDefaultAccelOptions(const AccelOptions& options);
AccelOptions DefaultAccelOptions();

// The reset after a device fault, most thorough first: the reset line, else the platform's fabric reset, else the
// IP's own soft path (`soft_reset`, may be empty; `soft_reset_name` says what it does). Returns the phrase for the
// warning ("PL reset (sim)", "no reset", ...). Never throws for a failing soft reset: the phrase says so.
std::string ResetAfterFault(const AccelOptions& options, Platform* platform, const std::function<void()>& soft_reset,
                            const std::string& soft_reset_name);

}  // namespace covis::drivers
