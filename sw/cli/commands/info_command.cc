// covis info: the accelerators the selected backend has, their identity registers and parameters.
#include <iostream>

#include "sw/accel/accel_options.h"
#include "sw/accel/accelerator.h"
#include "sw/accel/platform_report.h"
#include "sw/cli/accel_option.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"

namespace covis::cli {
namespace {

int DescribeTwin(const accel::AccelOptions& options, std::ostream& out) {
  // Every PL top this build has: each accelerator's driver picks its own top.
  for (const std::string& top : accel::TwinTops()) {
    const sim::PlTwinOptions& t = options.sim.twin;
    std::string why;
    const auto twin = accel::OpenPlatform(options, "", top, &why);
    out << "backend: sim (Verilator twin of the PL, '" << top << "' top, " << t.clock_hz / 1e6
        << " MHz fabric clock, DMA length register " << t.dma_length_bits << " bits, DDR " << t.ddr.bytes_per_cycle
        << " B/cycle, read latency " << t.ddr.read_latency_cycles << " cycles)\n";
    accel::DescribePlatform(*twin, out);
  }
  return 0;
}

int DescribeBoard(const accel::AccelOptions& options, std::ostream& out) {
  drivers::UioPlatform board(options.board);
  const std::string where = options.board.sysfs_root + "/class/uio";
  if (board.List().empty()) {
    if (options.backend == accel::Backend::kBoard) throw DeviceError("--accel board: no UIO devices under " + where);
    out << "backend: auto -> software (no UIO devices under " << where << ")"
        << (accel::TwinAvailable() ? "; `covis info --accel sim` shows the twin" : "") << "\n";
    return 0;
  }
  out << "backend: board (UIO devices under " << where << ")\n";
  try {
    accel::DescribePlatform(board, out);
  } catch (const DeviceError& e) {
    out << "  " << e.what() << "\n";
  }
  return 0;
}

int RunInfo(const std::vector<std::string>& argv) {
  Args args(argv, WithAccelOptions({}), {"--help"});
  if (args.Flag("--help")) {
    std::cout << "usage: covis info [--accel auto|board|sim|off] [options]\n\n"
                 "Lists the accelerators the backend has (board: UIO names, bus addresses, sysfs nodes; sim: every\n"
                 "PL top of the twin in this build), with their ID/VERSION registers and parameters.\n\noptions:\n"
              << AccelUsage();
    return 0;
  }
  accel::AccelOptions options = AccelFrom(args);
  options.log = false;
  switch (options.backend) {
    case accel::Backend::kOff:
      std::cout << "accelerators: off (--accel off): every kernel runs in software\n";
      return 0;
    case accel::Backend::kSim:
      return DescribeTwin(options, std::cout);
    case accel::Backend::kAuto:
    case accel::Backend::kBoard:
      return DescribeBoard(options, std::cout);
  }
  return 0;
}

}  // namespace
}  // namespace covis::cli

COVIS_CLI_COMMAND("info", "list the accelerators (board, twin) with their versions and parameters", covis::cli::RunInfo);
