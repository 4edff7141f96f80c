#include "Vpl_fast_top.h"
#include "sim/pl/pl_tops.h"
#include "sim/pl/pl_twin_impl.h"

namespace covis::sim {

std::unique_ptr<PlTwin> CreateFastTwin(const PlTwinOptions& options) {
  return std::make_unique<PlTwinImpl<Vpl_fast_top>>(
      options,
      std::vector<TwinSlot>{{"fast_accel", 0x4000'0000u, 0x1'0000u, 0, {"covis,fast-accel-1", "generic-uio"}},
                            {"fast_dma", 0x4001'0000u, 0x1'0000u, 1, {"covis,axi-dma-simple", "generic-uio"}},
                            {"fast_framer", 0x4002'0000u, 0x1'0000u, -1, {"covis,axis-video-framer-1", "generic-uio"}}});
}

}  // namespace covis::sim
