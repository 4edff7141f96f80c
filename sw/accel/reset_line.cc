#include "sw/accel/reset_line.h"

#include <algorithm>
#include <memory>
#include <stdexcept>

#include "drivers/gpio/gpio.h"
#include "sw/core/error.h"

namespace covis::accel {

namespace {
constexpr unsigned long kMaxGpioLine = 65535;
}  // namespace

std::function<bool()> GpioResetLine(const std::string& spec) {
  const size_t colon = spec.rfind(':');
  drivers::gpio::ResetLineOptions r;
  try {
    if (colon == std::string::npos || colon == 0) throw std::invalid_argument("no colon");
    r.chip = spec.substr(0, colon);
    const std::string digits = spec.substr(colon + 1);
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) throw std::invalid_argument("not a count");
    // A gpiochip numbers its lines in 16 bits; a larger value would be truncated to another line. Past five
    // significant digits it is out of range whatever the width of unsigned long (32 bits on the ARM).
    const size_t first = std::min(digits.find_first_not_of('0'), digits.size() - 1);
    const bool too_long = digits.size() - first > 5;
    const unsigned long value = too_long ? 0 : std::stoul(digits.substr(first));
    if (too_long || value > kMaxGpioLine) {
      throw InputError("option --reset-gpio: line " + digits + " must be in 0.." + std::to_string(kMaxGpioLine));
    }
    r.line = static_cast<unsigned>(value);
  } catch (const std::logic_error&) {
    throw InputError("option --reset-gpio expects CHIP:LINE (e.g. gpiochip0:54), got '" + spec + "'");
  }
  r.Check();
  auto line = std::make_shared<std::unique_ptr<drivers::gpio::ResetLine>>();
  return [r, line]() {
    try {
      if (!*line) *line = drivers::gpio::OpenResetLine(r);
      (*line)->Pulse();
      return true;
    } catch (const DeviceError&) {
      return false;
    }
  };
}

}  // namespace covis::accel
