#include "sw/accel/accel_options.h"

#include "sw/core/error.h"

namespace covis::accel {

Backend ParseBackend(const std::string& text) {
  if (text == "auto") return Backend::kAuto;
  if (text == "board") return Backend::kBoard;
  if (text == "sim") return Backend::kSim;
  if (text == "off") return Backend::kOff;
  throw InputError("accelerator backend '" + text + "' is not one of auto, board, sim, off");
}

const char* BackendName(Backend backend) {
  switch (backend) {
    case Backend::kAuto: return "auto";
    case Backend::kBoard: return "board";
    case Backend::kSim: return "sim";
    case Backend::kOff: return "off";
  }
  return "?";
}

bool TwinAvailable() {
#if COVIS_WITH_TWIN
  return true;
#else
  return false;
#endif
}

bool AccelOptions::FallsBack() const {
  if (on_fault != OnFault::kDefault) return on_fault == OnFault::kFallBack;
  return backend == Backend::kAuto || backend == Backend::kOff;
}

void AccelOptions::Check() const {
  if (timeout.count() <= 0) throw InputError("accelerator timeout must be positive");
  if (max_faults < 1 || max_faults > 1000000) {
    throw InputError("accelerator max_faults must be in 1..1000000, got " + std::to_string(max_faults));
  }
  if (backend == Backend::kBoard || backend == Backend::kAuto) board.Check();
  if (backend == Backend::kSim) {
    if (!TwinAvailable()) {
      throw InputError("--accel sim: this covis was built without the Verilator twin (COVIS_WITH_TWIN=OFF)");
    }
    sim.Check();
  }
}

}  // namespace covis::accel
