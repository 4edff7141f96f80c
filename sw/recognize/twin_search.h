#pragma once

#include <memory>

#include "sw/recognize/correspondence_search.h"

namespace covis {

// The "accel" backend on this machine: the match_accel Verilator twin (sim/match), fed the same u8 quantisation
// covis::Matcher uses (match::QuantizeOptions defaults), reporting the twin's counted cycles as fabric time at
// `clock_hz`. Lives in the executables that link covis_sim_match (twin_search.cc is compiled into them and
// registers "accel" with CreateCorrespondenceSearch).
std::unique_ptr<CorrespondenceSearch> CreateTwinSearch(double clock_hz = 150e6);

}  // namespace covis
