#pragma once
// The PL reset line of AccelOptions::reset_line from the CLI's spelling "CHIP:LINE" (e.g. gpiochip0:54, a PS EMIO
// output wired to the IPs' reset; drivers/gpio). The line is opened on the first fault, not before: a board
// without that line still runs until it needs the reset.

#include <functional>
#include <string>

namespace covis::accel {

// InputError when `spec` is not CHIP:LINE or names an invalid line. The function pulses the line and returns
// true, or returns false when the line cannot be opened or driven (the fallback then resets another way).
std::function<bool()> GpioResetLine(const std::string& spec);

}  // namespace covis::accel
