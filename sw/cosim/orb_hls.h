#pragma once
// The whole ORB frame on the HLS C-simulation of both kernels: the accelerated frame schedule
// (sw/orb/orb_accel_engine.h) with sim::OrbCsimIps in place of the driver, so golden == HLS checks the kernels
// under exactly the schedule the IPs run.

#include <opencv2/core.hpp>

#include "sw/orb/orb_accel_engine.h"
#include "sw/orb/orb_golden.h"

namespace covis {

struct OrbHlsFrame {
  OrbFeatures features;
  OrbRunStats run;  // per level: counts and the kernels' loop counts (not RTL cycles)
};

// Equals ExtractOrbGolden(gray, mask, options) bit for bit (orb_csim_test). Throws InputError for bad input (as
// ExtractOrbGolden), DeviceError if a kernel reports an error status or the image is wider or taller than the
// kernels' line buffers (COVIS_ORB_MAX_WIDTH, COVIS_ORB_MAX_HEIGHT).
OrbHlsFrame ExtractOrbHls(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options);

}  // namespace covis
