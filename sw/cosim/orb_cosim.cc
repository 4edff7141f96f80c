#include "sw/cosim/orb_cosim.h"

#include <cstring>

#include "sim/device/sim_platform.h"
#include "sw/core/error.h"
#include "sw/cosim/orb_hls.h"

namespace covis::cosim {

std::string OrbFeaturesDiff(const OrbFeatures& got, const OrbFeatures& expected) {
  if (got.keypoints.size() != expected.keypoints.size()) {
    return std::to_string(got.keypoints.size()) + " keypoints, expected " + std::to_string(expected.keypoints.size());
  }
  for (size_t i = 0; i < got.keypoints.size(); ++i) {
    const OrbKeypoint& a = got.keypoints[i];
    const OrbKeypoint& b = expected.keypoints[i];
    if (!(a == b)) {
      return "keypoint " + std::to_string(i) + " is level " + std::to_string(a.level) + " (" + std::to_string(a.x) +
             ", " + std::to_string(a.y) + ") harris " + std::to_string(a.harris) + " bin " +
             std::to_string(a.angle_bin) + ", expected level " + std::to_string(b.level) + " (" +
             std::to_string(b.x) + ", " + std::to_string(b.y) + ") harris " + std::to_string(b.harris) + " bin " +
             std::to_string(b.angle_bin);
    }
  }
  if (got.descriptors.size() != expected.descriptors.size() || got.descriptors.type() != expected.descriptors.type()) {
    return "descriptor matrix shape differs";
  }
  for (int r = 0; r < got.descriptors.rows; ++r) {
    if (std::memcmp(got.descriptors.ptr(r), expected.descriptors.ptr(r), got.descriptors.cols) != 0) {
      return "descriptor " + std::to_string(r) + " differs";
    }
  }
  return "";
}

accel::AccelOptions OrbCosimAccelOptions(double stall, uint64_t seed) {
  accel::AccelOptions a;
  a.backend = accel::Backend::kSim;
  a.sim.twin.top = OrbKernelSite().twin_top;
  a.sim.twin.ddr.size_bytes = 64ull << 20;
  if (stall > 0) a.sim.twin.ddr.SetAllStalls(stall, seed);
  a.timeout = std::chrono::milliseconds(100);  // fabric time per IP run; a 1226x370 level 0 pass is ~3 ms
  a.log = false;
  return a;
}

OrbCheck CheckOrbOnImage(const cv::Mat& gray, OrbAccelEngine* orb) {
  const OrbOptions& options = orb->options();
  OrbCheck check;
  check.size = gray.size();
  const OrbFeatures golden = ExtractOrbGolden(gray, cv::Mat(), options);
  check.golden_keypoints = golden.keypoints.size();

  std::string hls_diff;
  try {
    hls_diff = OrbFeaturesDiff(ExtractOrbHls(gray, cv::Mat(), options).features, golden);
  } catch (const DeviceError& e) {
    hls_diff = std::string("HLS kernel error: ") + e.what();
  }
  check.hls_equal = hls_diff.empty();

  auto* platform = dynamic_cast<sim::SimPlatform*>(orb->platform());
  uint64_t read0 = 0, written0 = 0;
  if (platform) {
    read0 = platform->twin().ddr().bytes_read();
    written0 = platform->twin().ddr().bytes_written();
  }
  const OrbFeatures rtl = orb->Extract(gray, cv::Mat());
  std::string rtl_diff;
  if (orb->fallback().last_backend() != "sim") {
    const std::string& reason = orb->fallback().last_reason().empty() ? orb->fallback().software_reason()
                                                                       : orb->fallback().last_reason();
    rtl_diff = "the twin did not run (" + (reason.empty() ? std::string("no ORB top") : reason) + ")";
  } else {
    rtl_diff = OrbFeaturesDiff(rtl, golden);
    check.run = orb->last_frame();
    if (platform) {
      check.ddr_bytes_read = platform->twin().ddr().bytes_read() - read0;
      check.ddr_bytes_written = platform->twin().ddr().bytes_written() - written0;
    }
  }
  check.rtl_equal = rtl_diff.empty();
  if (!hls_diff.empty()) check.mismatch = "HLS: " + hls_diff;
  if (!rtl_diff.empty()) check.mismatch += std::string(check.mismatch.empty() ? "" : "; ") + "RTL: " + rtl_diff;
  return check;
}

}  // namespace covis::cosim
