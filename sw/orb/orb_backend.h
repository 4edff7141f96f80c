#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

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

  // sw: the golden model. board / sim / auto: the factory drivers/orb registers (RegisterOrbAccelerator), which
  // runs the ORB IPs on a Zynq or in their Verilator twin with software fallback; a program that does not link it
  // gets DeviceError "ORB accelerator not available" for board / sim and the software backend for auto (logged
  // once). Throws InputError for invalid options.
  static std::unique_ptr<OrbBackend> Create(const OrbOptions& options);
};

// The accelerated backends live in drivers/orb, which sw/ does not link: drivers/orb registers one factory for
// board, sim and auto (OrbOptions::backend says which) from a source file compiled into the executable
// (CMake target covis_orb_accel), so a static library cannot drop the registration.
using OrbAcceleratorFactory = std::function<std::unique_ptr<OrbBackend>(const OrbOptions&)>;
void RegisterOrbAccelerator(OrbAcceleratorFactory factory);
bool OrbAcceleratorRegistered();

}  // namespace covis
