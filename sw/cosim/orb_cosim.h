#pragma once
// One ORB check: the golden model (sw/orb), the HLS C-simulation of both kernels under the same schedule
// (sw/cosim/orb_hls.h) and the RTL of both IPs in the PL twin through the ORB driver (covis::Orb's accelerated
// engine on the sim backend), on one image, plus what the twin measured. `covis cosim orb` prints one row per image;
// the cosim tests run the same check.

#include <cstdint>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "sw/accel/accel_options.h"
#include "sw/orb/orb_accel_engine.h"

namespace covis::cosim {

struct OrbCheck {
  cv::Size size;
  size_t golden_keypoints = 0;
  bool hls_equal = false;  // HLS C-sim features == golden, bit for bit
  bool rtl_equal = false;  // twin features == golden, bit for bit, and the twin (not the fallback) produced them
  std::string mismatch;    // the first difference (empty when both are equal)
  OrbRunStats run;         // the twin's frame: cycles, per level phases
  uint64_t ddr_bytes_read = 0, ddr_bytes_written = 0;  // the DDR model's counters over the frame
  bool equal() const { return hls_equal && rtl_equal; }
};

// The first difference between two results ("" when identical).
std::string OrbFeaturesDiff(const OrbFeatures& got, const OrbFeatures& expected);

// `orb` must run on the twin (an accelerator with the sim backend); it is reused across images, its twin keeps
// running. The golden and HLS sides use orb's options.
OrbCheck CheckOrbOnImage(const cv::Mat& gray, OrbAccelEngine* orb);

// The twin's options for the check: sim backend, top "orb", 100 ms of fabric time per IP run, seeded random DDR
// stalls on all five channels with probability `stall` (0 = off), no log lines.
accel::AccelOptions OrbCosimAccelOptions(double stall, uint64_t seed);

}  // namespace covis::cosim
