#include "sw/cli/accel_option.h"

#include <memory>

#include "drivers/gpio/gpio.h"
#include "sw/core/error.h"

namespace covis::cli {

std::set<std::string> WithAccelOptions(std::set<std::string> options) {
  options.insert({"--accel", "--accel-timeout-ms", "--reset-gpio", "--uio-root"});
  return options;
}

drivers::AccelOptions AccelOptionsFrom(const Args& args) {
  drivers::AccelOptions o;
  o.backend = drivers::ParseAccelBackend(args.GetChoice("--accel", {"auto", "board", "sim", "off"}, "auto"));
  const int timeout_ms = args.GetInt("--accel-timeout-ms", 200);
  if (timeout_ms < 1 || timeout_ms > 600000) {
    throw InputError("option --accel-timeout-ms must be in 1..600000, got " + std::to_string(timeout_ms));
  }
  o.timeout = std::chrono::milliseconds(timeout_ms);
  if (args.Has("--uio-root")) {
    const std::string root = args.Get("--uio-root", "/");
    o.board.sysfs_root = root + "/sys";
    o.board.dev_root = root + "/dev";
  }
  if (args.Has("--reset-gpio")) {
    const std::string spec = args.Get("--reset-gpio", "");
    const size_t colon = spec.rfind(':');
    drivers::gpio::ResetLineOptions r;
    try {
      if (colon == std::string::npos || colon == 0) throw std::invalid_argument("no colon");
      r.chip = spec.substr(0, colon);
      size_t used = 0;
      r.line = static_cast<unsigned>(std::stoul(spec.substr(colon + 1), &used));
      if (used != spec.size() - colon - 1) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw InputError("option --reset-gpio expects CHIP:LINE (e.g. gpiochip0:54), got '" + spec + "'");
    }
    r.Check();
    // Opened lazily, on the first fault: a board without that line still runs until it needs the reset.
    auto line = std::make_shared<std::unique_ptr<drivers::gpio::ResetLine>>();
    o.reset_line = [r, line]() {
      try {
        if (!*line) *line = drivers::gpio::OpenResetLine(r);
        (*line)->Pulse();
        return true;
      } catch (const DeviceError&) {
        return false;
      }
    };
  }
  o.Check();
  return o;
}

const char* AccelUsage() {
  return "  --accel auto|board|sim|off  where accelerated kernels run: auto (default) = the board when its\n"
         "                              accelerator is present, else software; sim = the Verilator twin of the PL;\n"
         "                              off = software. Results are identical; one log line says which ran.\n"
         "  --accel-timeout-ms N        per accelerator call (board: wall time; sim: fabric time), default 200\n"
         "  --reset-gpio CHIP:LINE      GPIO line wired to the PL reset, pulsed after an accelerator fault\n"
         "  --uio-root DIR              look for DIR/sys/class/uio and DIR/dev instead of / (tests, chroots)\n";
}

}  // namespace covis::cli
