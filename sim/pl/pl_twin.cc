#include "sim/pl/pl_twin.h"

#include "sim/pl/pl_tops.h"
#include "drivers/device/errors.h"

namespace covis::sim {

namespace {

// `top` is checked here rather than in PlTwinOptions::Check(): only this file knows the compiled tops.
void CheckTwinTopAvailable(const std::string& top) {
  bool known = false;
  for (const auto& name : AvailableTwinTops()) known = known || name == top;
  if (!known) {
    std::string list;
    for (const auto& name : AvailableTwinTops()) list += (list.empty() ? "" : ", ") + name;
    throw InputError("unknown twin top '" + top + "' (this build has: " + list + ")");
  }
}

}  // namespace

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
  CheckTwinTopAvailable(options.top);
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
