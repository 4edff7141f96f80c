// Registers drivers/orb as covis::Orb's board / sim / auto backend. Compiled into each executable that links the
// CMake target covis_orb_accel (an INTERFACE source), never into a static library, so the linker keeps it.
#include "drivers/orb/orb_accel_backend.h"

namespace {
const bool kRegistered = [] {
  covis::RegisterOrbAccelerator(
      [](const covis::OrbOptions& options) { return covis::drivers::CreateAcceleratedOrbBackend(options); });
  return true;
}();
}  // namespace
