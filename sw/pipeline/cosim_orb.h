#pragma once
// ORB whose hardware-side result is compared with the golden model on every call (the demo's detector).
//
// The hardware side is the ORB accelerator (covis::Orb with the accelerated backend) when this build and machine
// have it. Otherwise it is the part of ORB that does have an accelerator: FAST-9 + NMS of every pyramid level on
// the FAST IP (drivers/fast, twin or board), with the pyramid, selection, orientation and descriptors in software.
// Either way the hardware output (all features, or every level's corners) must equal the golden model's bit for
// bit, or detectAndCompute throws CosimMismatch; a call the driver ran in software after a fault is refused too
// (a fallback is not a hardware result).

#include <memory>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>

#include "sw/accel/accelerator.h"
#include "sw/core/accel_stats.h"
#include "sw/orb/orb.h"
#include "sw/orb/orb_options.h"
#include "sw/pipeline/cosim_check.h"

namespace covis {
class FastDetector;
namespace drivers {
class Platform;
}
}  // namespace covis

namespace covis::pipeline {

// Which hardware the detector uses: the ORB accelerator, the FAST IP per level, or (auto) the ORB accelerator when
// it answers a probe extraction on a small generated image and the FAST IP otherwise.
enum class DetectorHardware { kAuto, kOrbIp, kFastIp };
DetectorHardware ParseDetectorHardware(const std::string& name);  // "auto" | "orb" | "fast"; InputError otherwise

class CosimOrb : public cv::Feature2D {
 public:
  // The hardware is `accelerator`'s (shared with the pipeline's other kernels); its backend must be sim or board
  // (InputError otherwise). options.accel is ignored: the hardware and the golden side choose their own. kOrbIp
  // without a working ORB accelerator: DeviceError.
  CosimOrb(const OrbOptions& options, std::shared_ptr<accel::Accelerator> accelerator,
           DetectorHardware which = DetectorHardware::kAuto);
  ~CosimOrb() override;

  // Detection only (useProvidedKeypoints = false; InputError otherwise): the VO never describes given keypoints.
  void detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                        cv::OutputArray descriptors, bool useProvidedKeypoints = false) override;
  int descriptorSize() const override { return 32; }
  int descriptorType() const override { return CV_8U; }
  int defaultNorm() const override { return cv::NORM_HAMMING; }
  cv::String getDefaultName() const override { return "Feature2D.covis.CosimOrb"; }
  bool empty() const override { return false; }

  // Which kernels ran on the hardware, e.g. "ORB accelerator (sim)" or "FAST-9 per level on the FAST IP (sim)".
  const std::string& hardware() const { return hardware_; }
  bool whole_orb_on_fabric() const { return orb_hw_ != nullptr; }
  // Fabric cost of the last call (FAST mode: the sum over the levels, one phase per level).
  const AccelRunStats& last_run() const { return last_run_; }
  const CosimTotals& totals() const { return totals_; }
  // The FAST IP's platform in FAST mode (tests inject faults through it), nullptr otherwise.
  drivers::Platform* fast_platform();

 private:
  OrbFeatures ExtractWithFastIp(const cv::Mat& gray, const cv::Mat& mask);

  OrbOptions options_;
  std::string backend_name_;
  cv::Ptr<Orb> orb_hw_;  // the ORB accelerator, when there is one
  std::shared_ptr<accel::Accelerator> fast_accelerator_;
  std::unique_ptr<FastDetector> fast_hw_;
  std::string hardware_;
  AccelRunStats last_run_;
  CosimTotals totals_;
};

}  // namespace covis::pipeline
