#pragma once
// One ORB check: the golden model (sw/orb), the HLS C-simulation of both kernels under the same schedule (hls/orb)
// and the RTL of both IPs in the PL twin through the ORB driver (drivers/orb), on one image, plus what the twin
// measured. `covis cosim orb` prints one row per image; the cosim tests run the same check.

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/orb/accelerated_orb.h"
#include "sw/orb/orb_options.h"

namespace covis::sim {

struct OrbCheck {
  cv::Size size;
  size_t golden_keypoints = 0;
  bool hls_equal = false;  // HLS C-sim features == golden, bit for bit
  bool rtl_equal = false;  // twin features == golden, bit for bit, and the twin (not the fallback) produced them
  std::string mismatch;    // the first difference (empty when both are equal)
  drivers::OrbRunStats run;  // the twin's frame: cycles, per level phases
  uint64_t ddr_bytes_read = 0, ddr_bytes_written = 0;  // the DDR model's counters over the frame
  bool equal() const { return hls_equal && rtl_equal; }
};

// The first difference between two results ("" when identical).
std::string OrbFeaturesDiff(const OrbFeatures& got, const OrbFeatures& expected);

// `orb` must have been made with AccelBackend::kSim (it is reused across images; its twin keeps running).
OrbCheck CheckOrbOnImage(const cv::Mat& gray, const OrbOptions& options, drivers::AcceleratedOrb* orb);

// A twin-backed AcceleratedOrb for the check: sim backend, top "orb", `timeout` of fabric time per IP run,
// seeded random DDR stalls on all five channels with probability `stall` (0 = off), no log lines.
drivers::AccelOptions OrbCosimAccelOptions(double stall, uint64_t seed);

}  // namespace covis::sim
