#pragma once
// `covis cosim <kernel>`: each kernel registers a handler from its own command file
// (sw/cli/commands/cosim_<kernel>_command.cc), and the dispatcher (commands/cosim_command.cc) lists them.

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace covis::cli {

// Gets the arguments after `covis cosim <kernel>`, returns the exit code (non-zero on any mismatch).
using CosimFn = std::function<int(const std::vector<std::string>& args)>;

struct CosimKernel {
  std::string summary;
  CosimFn run;
};

std::map<std::string, CosimKernel>& CosimKernels();

struct CosimRegistration {
  CosimRegistration(const std::string& kernel, const std::string& summary, CosimFn run) {
    CosimKernels()[kernel] = CosimKernel{summary, std::move(run)};
  }
};

}  // namespace covis::cli

#define COVIS_COSIM_CONCAT2(a, b) a##b
#define COVIS_COSIM_CONCAT(a, b) COVIS_COSIM_CONCAT2(a, b)
// COVIS_COSIM_KERNEL("fast", "one-line summary", RunFastCosim);
#define COVIS_COSIM_KERNEL(kernel, summary, fn) \
  static const ::covis::cli::CosimRegistration COVIS_COSIM_CONCAT(covis_cosim_kernel_, __LINE__)(kernel, summary, fn)
