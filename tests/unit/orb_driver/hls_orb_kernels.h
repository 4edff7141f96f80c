#pragma once
// The fake platform's kernels as hls/orb's C-simulation (sim::RunOrbLevelCsim / sim::RunOrbPatchCsim): the driver
// and the frame schedule then run the HLS kernels themselves on the fake memory.

#include "tests/unit/orb_driver/fake_orb_platform.h"

namespace covis::test {

FakeOrbKernels HlsOrbKernels();

}  // namespace covis::test
