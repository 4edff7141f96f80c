#pragma once
// One factory per compiled PL top (each in its own translation unit, so that each Verilated model is only
// included once).

#include <memory>

#include "sim/pl/pl_twin.h"

namespace covis::sim {

std::unique_ptr<PlTwin> CreateLoopbackTwin(const PlTwinOptions& options);
#ifdef COVIS_TWIN_HAS_FAST
std::unique_ptr<PlTwin> CreateFastTwin(const PlTwinOptions& options);
#endif
#ifdef COVIS_TWIN_HAS_MATCH
std::unique_ptr<PlTwin> CreateMatchTwin(const PlTwinOptions& options);
#endif
#ifdef COVIS_TWIN_HAS_ORB
std::unique_ptr<PlTwin> CreateOrbTwin(const PlTwinOptions& options);
#endif

}  // namespace covis::sim
