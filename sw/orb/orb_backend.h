#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_options.h"

namespace covis {

// Where ORB extraction runs. Every backend returns exactly what ExtractOrbGolden / DescribeOrbGolden return for the
// same input: the accelerated paths are checked against the software one bit for bit.
class OrbBackend {
 public:
  virtual ~OrbBackend() = default;
  virtual std::string Name() const = 0;
  virtual OrbFeatures Extract(const cv::Mat& gray, const cv::Mat& mask) = 0;
  virtual OrbFeatures Describe(const cv::Mat& gray, const std::vector<OrbKeypoint>& keypoints) = 0;

  // sw: the golden model. board / sim: the ORB accelerator on a Zynq or its Verilator twin, which do not exist yet:
  // DeviceError "ORB accelerator not available". auto: the accelerator if present, else sw (logged once).
  // Throws InputError for invalid options.
  static std::unique_ptr<OrbBackend> Create(const OrbOptions& options);
};

}  // namespace covis
