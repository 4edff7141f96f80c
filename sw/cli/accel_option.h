#pragma once
// The --accel option every subcommand that runs a kernel shares: which backend runs the accelerated kernels.
//   --accel auto|board|sim|off   auto (default): the board if its accelerator is present, else software
//   --backend B                  alias of --accel: auto|board|sim as --accel; off, sw, bf and flann
//                                mean --accel off (bf / flann also pick the software search, as --search does)
//   --search bf|flann            software search of subcommands that have two (match, recognize; WithSearchOption):
//                                bf = exact SIMD brute force (default), flann = approximate FLANN. It is what runs
//                                when the accelerator does not (off, auto without a board, fallback after a fault)
//   --accel-timeout-ms N         per accelerator call (board: wall time; sim: simulated fabric time); default 200
//   --reset-gpio CHIP:LINE       a GPIO line wired to the PL reset, pulsed after a device fault (board)
//   --uio-root DIR               where sysfs and /dev are (DIR/sys, DIR/dev); default / (for tests and chroots)
//   --uio-map uio|devmem         board registers through the UIO mapping (default) or /dev/mem (UioOptions::use_devmem)
//
// Usage in a subcommand:
//   covis::cli::Args args(argv, covis::cli::WithAccelOptions({"--image"}), {});
//   options.accel = covis::cli::AccelFrom(args);   // FastDetectorOptions, OrbOptions, MatcherOptions
//   options.search = covis::match::ParseSoftwareSearch(covis::cli::SoftwareSearchFrom(args));  // the matcher
// A pipeline running several kernels makes one accel::Accelerator from those options and hands it to each.

#include <set>
#include <string>

#include "sw/accel/accel_options.h"
#include "sw/cli/args.h"

namespace covis::cli {

// `options` plus the accelerator options (--accel, --backend, --accel-timeout-ms, --reset-gpio, --uio-root,
// --uio-map; all take a value).
std::set<std::string> WithAccelOptions(std::set<std::string> options);
// `options` plus --search (only for subcommands with two software searches).
std::set<std::string> WithSearchOption(std::set<std::string> options);

// The parsed options. InputError naming the option on a bad value, and when --accel and --backend disagree.
accel::AccelOptions AccelFrom(const Args& args);

// "bf" (default) or "flann", from --search or --backend bf|flann; InputError when they disagree.
std::string SoftwareSearchFrom(const Args& args);

// "auto", "board", "sim", or `software_name` for off.
std::string KernelBackendName(const accel::AccelOptions& options, const std::string& software_name);

// The lines for a subcommand's --help.
const char* AccelUsage();
const char* SearchUsage();

}  // namespace covis::cli
