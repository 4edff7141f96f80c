// covis info: the accelerators the selected backend has, their identity registers and parameters.
#include <cstdio>
#include <iostream>

#include "drivers/accel/accel.h"
#include "drivers/fast/fast_driver.h"
#include "regs/fast_regs.h"
#include "sim/pl/pl_twin.h"
#if COVIS_HAVE_MATCH_DRIVER
#include "drivers/match/match_driver.h"
#include "regs/match_regs.h"
#endif
#include "sw/cli/accel_option.h"
#include "sw/cli/command.h"
#include "drivers/device/errors.h"
#include "drivers/device/hex.h"

namespace covis::drivers {
namespace {

void Describe(Platform& platform, std::ostream& out) {
  const auto list = platform.List();
  if (list.empty()) {
    out << "  (no devices)\n";
    return;
  }
  for (const auto& info : list) {
    out << "  " << info.name << std::string(14 - std::min<size_t>(info.name.size(), 13), ' ') << Hex(info.base_address)
        << "  " << Hex(info.window_size) << " bytes  " << info.location << "\n";
  }
  // Identity of the IPs this build has drivers for.
  for (const auto& info : list) {
    if (info.name == "fast_accel") {
      try {
        FastDriver fast(platform, FastDriverOptions{});
        out << "  fast_accel: ID " << Hex(regs::fast::kIdValue) << " (FAST), version " << Hex(fast.version())
            << ", MAX_WIDTH " << fast.max_width() << ", max height " << regs::fast::kMaxHeight
            << "; driver speaks major " << regs::fast::kVersionMajor << ": usable\n";
      } catch (const DeviceError& e) {
        out << "  fast_accel: NOT usable: " << e.what() << "\n";
      }
    }
#if COVIS_HAVE_MATCH_DRIVER
    if (info.name == "match_accel") {
      try {
        MatchDriver match(platform, MatchDriverOptions{});
        out << "  match_accel: ID " << Hex(regs::match::kIdValue) << " (MATC), version " << Hex(match.version())
            << ", LANES " << match.lanes() << ", TRAIN_WORDS " << match.train_words() << " (on chip: "
            << match.TileRows(match::Metric::kHamming, 32) << " ORB rows, "
            << match.TileRows(match::Metric::kSquaredL2, 352) << " SHOT352 rows); driver speaks major "
            << regs::match::kVersionMajor << ": usable\n";
      } catch (const DeviceError& e) {
        out << "  match_accel: NOT usable: " << e.what() << "\n";
      }
    }
#endif
  }
  const DmaRegion region = platform.dma_region();
  out << "  DMA memory: " << Hex(region.bus_base) << " + " << region.size << " bytes\n";
}

int RunInfo(const std::vector<std::string>& argv) {
  cli::Args args(argv, cli::WithAccelOptions({}), {"--help"});
  if (args.Flag("--help")) {
    std::cout << "usage: covis info [--accel auto|board|sim|off] [options]\n\n"
                 "Lists the accelerators the backend has (board: UIO names, bus addresses, sysfs nodes; sim: every\n"
                 "PL top of the twin in this build), with their ID/VERSION registers and parameters.\n\noptions:\n"
              << cli::AccelUsage();
    return 0;
  }
  AccelOptions options = cli::AccelOptionsFrom(args);
  options.log = false;
  std::ostream& out = std::cout;
  if (options.backend == AccelBackend::kOff) {
    out << "accelerators: off (--accel off): every kernel runs in software\n";
    return 0;
  }
  if (options.backend == AccelBackend::kSim) {
    // Every PL top this build has: each accelerator's driver picks its own top.
    for (const std::string& top : sim::AvailableTwinTops()) {
      SimOptions o = options.sim;
      o.twin.top = top;
      SimPlatform twin(o);
      out << "backend: sim (Verilator twin of the PL, '" << top << "' top, " << o.twin.clock_hz / 1e6
          << " MHz fabric clock, DMA length register " << o.twin.dma_length_bits << " bits, DDR "
          << o.twin.ddr.bytes_per_cycle << " B/cycle, read latency " << o.twin.ddr.read_latency_cycles << " cycles)\n";
      Describe(twin, out);
    }
    return 0;
  }
  UioPlatform board(options.board);
  const bool present = !board.List().empty();
  if (!present) {
    const std::string where = options.board.sysfs_root + "/class/uio";
    if (options.backend == AccelBackend::kBoard) throw DeviceError("--accel board: no UIO devices under " + where);
    out << "backend: auto -> software (no UIO devices under " << where
        << "); `covis info --accel sim` shows the twin\n";
    return 0;
  }
  out << "backend: board (UIO devices under " << options.board.sysfs_root << "/class/uio)\n";
  try {
    Describe(board, out);
  } catch (const DeviceError& e) {
    out << "  " << e.what() << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace covis::drivers

COVIS_CLI_COMMAND("info", "list the accelerators (board, twin) with their versions and parameters",
                  covis::drivers::RunInfo);
