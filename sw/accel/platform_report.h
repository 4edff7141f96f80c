#pragma once
// What `covis info` prints of a platform: its devices, the identity and parameters of the IPs this build has
// drivers for, the DMA memory. In the seam because it asks the drivers.

#include <ostream>
#include <string>
#include <vector>

#include "drivers/device/device.h"

namespace covis::accel {

void DescribePlatform(drivers::Platform& platform, std::ostream& out);

// The PL tops of the twin in this build (empty in a build without the twin).
std::vector<std::string> TwinTops();

}  // namespace covis::accel
