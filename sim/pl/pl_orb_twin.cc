#include "Vpl_orb_top.h"
#include "sim/pl/pl_tops.h"
#include "sim/pl/pl_twin_impl.h"

namespace covis::sim {

// Slot 0 orb_level_accel, slot 1 orb_patch_accel (hw/top/rtl/pl_orb_top.sv); both masters share HP0 through
// axi_hp_arbiter. Without the orb_patch RTL the top decodes slot 1 to DECERR and it is not listed.
std::unique_ptr<PlTwin> CreateOrbTwin(const PlTwinOptions& options) {
  std::vector<TwinSlot> slots{{"orb_level_accel", 0x4000'0000u, 0x1'0000u, 0, {"covis,orb-level-accel-1", "generic-uio"}}};
#ifdef COVIS_TWIN_ORB_HAS_PATCH
  slots.push_back({"orb_patch_accel", 0x4001'0000u, 0x1'0000u, 1, {"covis,orb-patch-accel-1", "generic-uio"}});
#endif
  return std::make_unique<PlTwinImpl<Vpl_orb_top>>(options, std::move(slots));
}

}  // namespace covis::sim
