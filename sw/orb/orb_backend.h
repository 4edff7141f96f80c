#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/accel/accelerator.h"
#include "sw/core/accel_stats.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_options.h"

namespace covis {

// Where ORB extraction runs. Every backend returns exactly what ExtractOrbGolden / DescribeOrbGolden return for the
// same input: the accelerated paths are checked against the software one bit for bit.
class OrbBackend {
 public:
  virtual ~OrbBackend() = default;
  // "sw" for the golden model; an accelerated backend names what ran last ("sim", "board", or "sw" after a
  // fallback).
  virtual std::string Name() const = 0;
  virtual OrbFeatures Extract(const cv::Mat& gray, const cv::Mat& mask) = 0;
  virtual OrbFeatures Describe(const cv::Mat& gray, const std::vector<OrbKeypoint>& keypoints) = 0;
  // What the last Extract / Describe cost: backend "software" and no cycles unless it ran on the fabric.
  virtual AccelRunStats LastRun() const { return AccelRunStats{}; }

  // The one factory. Off (options.accel, or the options of `accelerator` when one is given): the golden model.
  // Otherwise the accelerated engine (sw/orb/orb_accel_engine.h), which runs both ORB IPs on the board or in their
  // twin and falls back to the golden model (one warning) when they are absent or fail. `accelerator` is the one a
  // pipeline shares between its kernels; without it the engine makes its own from options.accel. Throws
  // InputError for invalid options.
  static std::unique_ptr<OrbBackend> Create(const OrbOptions& options,
                                            std::shared_ptr<accel::Accelerator> accelerator = {});
};

}  // namespace covis
