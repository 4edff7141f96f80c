#include "sim/pl/pl_twin.h"

#include "sim/pl/pl_tops.h"
#include "sw/core/error.h"

namespace covis::sim {

void PlTwinOptions::Check() const {
  bool known = false;
  for (const auto& name : AvailableTwinTops()) known = known || name == top;
  if (!known) {
    std::string list;
    for (const auto& name : AvailableTwinTops()) list += (list.empty() ? "" : ", ") + name;
    throw InputError("unknown twin top '" + top + "' (this build has: " + list + ")");
  }
  if (!(clock_hz >= 1e6 && clock_hz <= 1e9)) {
    throw InputError("twin clock " + std::to_string(clock_hz) + " Hz must be in 1 MHz..1 GHz");
  }
  if (dma_length_bits < 8 || dma_length_bits > 26) {
    throw InputError("DMA length register width " + std::to_string(dma_length_bits) + " must be 8..26 bits (PG021)");
  }
  ddr.Check();
}

const char* AxiRespName(AxiResp resp) {
  switch (resp) {
    case AxiResp::kOkay: return "OKAY";
    case AxiResp::kExOkay: return "EXOKAY";
    case AxiResp::kSlvErr: return "SLVERR";
    case AxiResp::kDecErr: return "DECERR";
    case AxiResp::kTimeout: return "no response";
  }
  return "?";
}

std::vector<std::string> AvailableTwinTops() {
  std::vector<std::string> tops;
#ifdef COVIS_TWIN_HAS_FAST
  tops.push_back("fast");
#endif
#ifdef COVIS_TWIN_HAS_MATCH
  tops.push_back("match");
#endif
#ifdef COVIS_TWIN_HAS_ORB
  tops.push_back("orb");
#endif
  tops.push_back("loopback");
  return tops;
}

std::unique_ptr<PlTwin> CreatePlTwin(const PlTwinOptions& options) {
  options.Check();
#ifdef COVIS_TWIN_HAS_FAST
  if (options.top == "fast") return CreateFastTwin(options);
#endif
#ifdef COVIS_TWIN_HAS_MATCH
  if (options.top == "match") return CreateMatchTwin(options);
#endif
#ifdef COVIS_TWIN_HAS_ORB
  if (options.top == "orb") return CreateOrbTwin(options);
#endif
  return CreateLoopbackTwin(options);
}

}  // namespace covis::sim
