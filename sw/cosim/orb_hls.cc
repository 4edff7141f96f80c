#include "sw/cosim/orb_hls.h"

#include "sim/orb/orb_csim.h"

namespace covis {

OrbHlsFrame ExtractOrbHls(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options) {
  sim::OrbCsimIps ips;
  OrbHlsFrame frame;
  frame.features = RunOrbFrame(ips, gray, mask, options, &frame.run);
  return frame;
}

}  // namespace covis
