#include "Vpl_match_top.h"
#include "sim/pl/pl_tops.h"
#include "sim/pl/pl_twin_impl.h"

namespace covis::sim {

std::unique_ptr<PlTwin> CreateMatchTwin(const PlTwinOptions& options) {
  return std::make_unique<PlTwinImpl<Vpl_match_top>>(
      options,
      std::vector<TwinSlot>{{"match_accel", 0x4000'0000u, 0x1'0000u, 0, {"covis,match-accel-2", "generic-uio"}},
                            {"match_dma", 0x4001'0000u, 0x1'0000u, 1, {"covis,axi-dma-simple", "generic-uio"}}});
}

}  // namespace covis::sim
