#include "sw/accel/reset_line.h"

#include <memory>
#include <stdexcept>

#include "drivers/gpio/gpio.h"
#include "sw/core/error.h"

namespace covis::accel {

std::function<bool()> GpioResetLine(const std::string& spec) {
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
