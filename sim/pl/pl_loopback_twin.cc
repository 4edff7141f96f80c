#include "Vpl_loopback_top.h"
#include "sim/pl/pl_tops.h"
#include "sim/pl/pl_twin_impl.h"

namespace covis::sim {

std::unique_ptr<PlTwin> CreateLoopbackTwin(const PlTwinOptions& options) {
  // Slot 0 is deliberately empty (DECERR); the DMA sits where fast_dma sits in the FAST top.
  return std::make_unique<PlTwinImpl<Vpl_loopback_top>>(
      options, std::vector<TwinSlot>{{"loopback_dma", 0x4001'0000u, 0x1'0000u, 1, {"covis,axi-dma-simple", "generic-uio"}}});
}

}  // namespace covis::sim
