#pragma once
// The --accel option every subcommand shares: which backend runs the accelerated kernels.
//   --accel auto|board|sim|off   auto (default): the board if its accelerator is present, else software
//   --accel-timeout-ms N         per accelerator call (board: wall time; sim: simulated fabric time); default 200
//   --reset-gpio CHIP:LINE       a GPIO line wired to the PL reset, pulsed after a device fault (board)
//   --uio-root DIR               where sysfs and /dev are (DIR/sys, DIR/dev); default / (for tests and chroots)
// Usage in a subcommand:
//   covis::cli::Args args(argv, covis::cli::WithAccelOptions({"--image"}), {});
//   covis::drivers::AccelOptions accel = covis::cli::AccelOptionsFrom(args);

#include <set>
#include <string>

#include "drivers/accel/accel.h"
#include "sw/cli/args.h"

namespace covis::cli {

// `options` plus the names of the accelerator options (all take a value).
std::set<std::string> WithAccelOptions(std::set<std::string> options);

// InputError naming the option on a bad value.
drivers::AccelOptions AccelOptionsFrom(const Args& args);

// The lines for a subcommand's --help.
const char* AccelUsage();

}  // namespace covis::cli
