// `covis cosim <kernel> [options]`: dispatches to the handler the kernel registered (cosim_registry.h).
#include <iostream>

#include "sw/cli/cosim_registry.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"

namespace covis::cli {

std::map<std::string, CosimKernel>& CosimKernels() {
  static std::map<std::string, CosimKernel> kernels;
  return kernels;
}

namespace {

void PrintUsage(std::ostream& out) {
  out << "usage: covis cosim <kernel> [options]\n"
         "Runs the kernel's golden model, HLS C-simulation and RTL (Verilator twin) on real data and prints\n"
         "the bit-exactness check per image; the exit code is non-zero on any mismatch.\n\nkernels:\n";
  for (const auto& [name, kernel] : CosimKernels()) {
    out << "  " << name << std::string(10 - std::min<size_t>(name.size(), 9), ' ') << kernel.summary << "\n";
  }
  out << "\n`covis cosim <kernel> --help` describes the kernel's options.\n";
}

int RunCosim(const std::vector<std::string>& args) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    PrintUsage(std::cout);
    return 0;
  }
  auto it = CosimKernels().find(args[0]);
  if (it == CosimKernels().end()) {
    std::string known;
    for (const auto& [name, kernel] : CosimKernels()) known += (known.empty() ? "" : ", ") + name;
    throw InputError("unknown cosim kernel '" + args[0] + "' (known: " + known + ")");
  }
  return it->second.run(std::vector<std::string>(args.begin() + 1, args.end()));
}

}  // namespace
}  // namespace covis::cli

COVIS_CLI_COMMAND("cosim", "golden == HLS == RTL check of a kernel on real data (covis cosim <kernel>)",
                  covis::cli::RunCosim);
