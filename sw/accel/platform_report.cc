#include "sw/accel/platform_report.h"

#include <algorithm>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"
#include "drivers/fast/fast_driver.h"
#include "drivers/match/match_driver.h"
#include "drivers/orb/orb_driver.h"
#include "regs/fast_regs.h"
#include "regs/match_regs.h"
#include "regs/orb_level_regs.h"

#if COVIS_WITH_TWIN
#include "sim/pl/pl_twin.h"
#endif

namespace covis::accel {
namespace {

void DescribeFast(drivers::Platform& platform, std::ostream& out) {
  try {
    drivers::FastDriver fast(platform, drivers::FastDriverOptions{});
    out << "  fast_accel: FAST (ID " << Hex(regs::fast::kIdValue) << "), identified by " << fast.identity().Describe()
        << "; MAX_WIDTH " << fast.max_width() << ", max height " << regs::fast::kMaxHeight << "; driver speaks major "
        << regs::fast::kVersionMajor << ": usable\n";
  } catch (const DeviceError& e) {
    out << "  fast_accel: NOT usable: " << e.what() << "\n";
  }
}

void DescribeMatch(drivers::Platform& platform, std::ostream& out) {
  try {
    drivers::MatchDriver match(platform, drivers::MatchDriverOptions{});
    out << "  match_accel: MATC (ID " << Hex(regs::match::kIdValue) << "), identified by " << match.identity().Describe()
        << "; LANES " << match.lanes() << ", TRAIN_WORDS " << match.train_words() << " (on chip: "
        << match.TileRows(drivers::match::Metric::kHamming, 32) << " ORB rows, "
        << match.TileRows(drivers::match::Metric::kSquaredL2, 352) << " SHOT352 rows); driver speaks major "
        << regs::match::kVersionMajor << ": usable\n";
  } catch (const DeviceError& e) {
    out << "  match_accel: NOT usable: " << e.what() << "\n";
  }
}

void DescribeOrb(drivers::Platform& platform, std::ostream& out) {
  try {
    drivers::OrbDriver orb(platform, drivers::OrbDriverOptions{});
    out << "  orb_level_accel + orb_patch_accel: ORB, identified by " << orb.level_identity().Describe() << " / "
        << orb.patch_identity().Describe() << "; MAX_WIDTH " << orb.max_width() << ", MAX_HEIGHT " << orb.max_height()
        << "; driver speaks major " << regs::orb_level::kVersionMajor << ": usable\n";
  } catch (const DeviceError& e) {
    out << "  orb_level_accel + orb_patch_accel: NOT usable: " << e.what() << "\n";
  }
}

}  // namespace

void DescribePlatform(drivers::Platform& platform, std::ostream& out) {
  const auto list = platform.List();
  if (list.empty()) {
    out << "  (no devices)\n";
    return;
  }
  for (const auto& info : list) {
    out << "  " << info.name << std::string(14 - std::min<size_t>(info.name.size(), 13), ' ') << Hex(info.base_address)
        << "  " << Hex(info.window_size) << " bytes  " << info.location << "\n";
  }
  for (const auto& info : list) {
    if (info.name == "fast_accel") DescribeFast(platform, out);
    if (info.name == "match_accel") DescribeMatch(platform, out);
    if (info.name == "orb_level_accel") DescribeOrb(platform, out);
  }
  const drivers::DmaRegion region = platform.dma_region();
  out << "  DMA memory: " << Hex(region.bus_base) << " + " << region.size << " bytes\n";
}

std::vector<std::string> TwinTops() {
#if COVIS_WITH_TWIN
  return sim::AvailableTwinTops();
#else
  return {};
#endif
}

}  // namespace covis::accel
