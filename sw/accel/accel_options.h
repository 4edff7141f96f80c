#pragma once
// Where the accelerated kernels (FAST, ORB, the matcher) run. Every kernel's options carry one of these
// (FastDetectorOptions, OrbOptions, MatcherOptions), and every kernel's factory hands it to the same Accelerator
// (accelerator.h), so the choice, the board settings and the twin settings are written once:
//   auto  - the board when the kernel's accelerator is present under /sys/class/uio, otherwise software; a fault
//           of the device makes the kernel fall back to software with a warning;
//   board - the board: a DeviceError when it is absent, and when it faults (after the PL reset);
//   sim   - the Verilator twin of the PL (cycle counts, fabric time); a fault is a DeviceError as on the board;
//           an InputError in a build without the twin;
//   off   - software only.
// `on_fault` overrides what a fault does (a fault-injection run of the twin falls back on purpose).
// The CLI spells it --accel auto|board|sim|off (sw/cli/accel_option.h).

#include <chrono>
#include <functional>
#include <string>

#include "drivers/device/uio_platform.h"
#include "sim/pl/twin_options.h"

namespace covis::accel {

enum class Backend { kAuto, kBoard, kSim, kOff };

// What a device fault of a kernel does: kDefault = fall back under auto (and on a platform the caller gave,
// Accelerator::OnPlatform), fail under board and sim.
enum class OnFault { kDefault, kFallBack, kFail };

// "auto", "board", "sim", "off"; InputError listing the choices otherwise.
Backend ParseBackend(const std::string& text);
const char* BackendName(Backend backend);

// Whether this build has the Verilator twin (CMake option COVIS_WITH_TWIN).
bool TwinAvailable();

struct AccelOptions {
  Backend backend = Backend::kAuto;
  drivers::UioOptions board;
  // The twin's settings. Its PL top is the kernel's own ("fast", "orb", "match") unless `sim.twin.top` names
  // another one than the default.
  sim::SimOptions sim;
  // Optional hardware reset of the PL (a GPIO line wired to the IPs' reset, drivers/gpio/gpio.h). Called after a
  // device fault; returns false when it could not reset. Without it the platform's own reset, then the IPs' soft
  // resets are used.
  std::function<bool()> reset_line;
  std::chrono::microseconds timeout{200'000};  // per accelerator call (board: wall time; twin: fabric time)
  bool log = true;                             // the one line saying which backend ran, and fault warnings
  OnFault on_fault = OnFault::kDefault;
  // Faults of one kernel survived by falling back before it runs in software for good. Between them each call
  // tries the fabric again after the PL reset (a fault with no reset to clear it ends the retries at once).
  int max_faults = 1;

  // Whether a device fault falls back to software (true) or is the caller's DeviceError (false).
  bool FallsBack() const;

  // InputError naming the field; also for sim in a build without the twin.
  void Check() const;
};

}  // namespace covis::accel
