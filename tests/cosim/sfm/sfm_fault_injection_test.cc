// Fault injection across a real sequence: the twin's DDR port fails at random (SLVERR, DECERR, a hang until the
// PL reset) while covis sfm runs with the front end on the twin, set to fall back and retry. Every frame must
// equal the software path's (the run's own frame-by-frame comparison), and the faults the kernels survived are
// counted. The default suite runs 8 frames, the slow suite the whole sequence (COVIS_FAULT_FRAMES=0).
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/sfm/run.h"

#ifndef COVIS_FAULT_FRAMES
#define COVIS_FAULT_FRAMES 8
#endif

namespace covis::sfm {
namespace {
namespace fs = std::filesystem;

TEST(SfmFaultInjection, EveryFrameEqualsTheSoftwarePathAndTheFaultsAreSurvived) {
  const auto kitti = FindDataFile("kitti07-mini");
  if (!kitti) GTEST_SKIP() << "kitti07-mini not found under " << DataDir();
  RunOptions o;
  o.data = kitti->string();
  o.max_frames = COVIS_FAULT_FRAMES;
  o.out = fs::temp_directory_path() / ("covis_sfm_fault_injection_" + std::to_string(::getpid()));
  o.force = true;
  o.vo.front_end.backend = FrontEndBackend::kSim;
  accel::AccelOptions& a = o.vo.front_end.accel;
  a.on_fault = accel::OnFault::kFallBack;
  a.max_faults = 1000000;
  a.log = false;
  // A hang costs the whole timeout in simulated cycles: 20 ms of fabric time is 1.6x a KITTI ORB frame.
  a.timeout = std::chrono::milliseconds(20);
  // About one fault in a few ORB frames (tens of thousands of bursts each), fewer in the matcher's calls.
  a.sim.twin.ddr.fault_slverr = a.sim.twin.ddr.fault_decerr = a.sim.twin.ddr.fault_hang = 5e-7;
  a.sim.twin.ddr.fault_seed = 7;

  const RunReport r = RunSfm(o);
  std::printf("%s", FormatReport(r).c_str());
  fs::remove_all(o.out);

  ASSERT_TRUE(r.compared);
  EXPECT_EQ(r.differing_frames, 0) << "a frame differs from the software path under injected faults";
  EXPECT_EQ(r.max_pose_difference, 0.0);
  int faults = 0, fabric_calls = 0;
  for (const accel::KernelUse& use : r.kernels) {
    faults += use.faults;
    fabric_calls += use.fabric_calls;
    EXPECT_FALSE(use.gave_up) << use.Describe();
  }
  EXPECT_GT(faults, 0) << "no fault was injected: the run shows nothing";
  EXPECT_GT(fabric_calls, 0) << "nothing ran on the twin between the faults";
  std::printf("faults survived: %d, fabric calls: %d\n", faults, fabric_calls);
}

}  // namespace
}  // namespace covis::sfm
