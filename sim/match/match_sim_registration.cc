// Registers the Verilator twin as covis::Matcher's "sim" backend (compiled into the covis executable).
#include "sim/match/match_twin.h"
#include "sw/match/engine_registry.h"

COVIS_REGISTER_KNN_ENGINE("sim", [] { return covis::sim::CreateMatchTwinEngine(); });
