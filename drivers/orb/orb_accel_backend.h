#pragma once
// covis::Orb's board / sim / auto backends (sw/orb/orb_backend.h) on AcceleratedOrb. The backend choice comes from
// OrbOptions::backend; the timeout, reset line, board paths and twin settings from drivers::DefaultAccelOptions()
// (which the CLI's --accel option installs) unless given here.

#include <memory>

#include "drivers/accel/accel.h"
#include "drivers/orb/accelerated_orb.h"
#include "sw/orb/orb_backend.h"

namespace covis::drivers {

// auto -> AccelBackend::kAuto, board -> kBoard, sim -> kSim, sw -> kOff.
AccelBackend OrbAccelBackend(OrbBackendKind kind);

// The backend for `options` with `accel`'s settings (its backend field is replaced by options.backend's).
std::unique_ptr<OrbBackend> CreateAcceleratedOrbBackend(const OrbOptions& options, const AccelOptions& accel);
// The same with DefaultAccelOptions(): what RegisterOrbAccelerator gets (orb_accel_registration.cc).
std::unique_ptr<OrbBackend> CreateAcceleratedOrbBackend(const OrbOptions& options);

// The AcceleratedOrb behind a backend this file created (nullptr for any other backend), for tools that want the
// driver's detailed record or the platform (the cosimulation, benchmarks).
AcceleratedOrb* AcceleratedOrbOf(OrbBackend& backend);

}  // namespace covis::drivers
