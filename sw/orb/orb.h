#pragma once

#include <memory>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>

#include "sw/orb/orb_backend.h"
#include "sw/orb/orb_options.h"

namespace covis {

// ORB with cv::ORB's interface, computed by the integer golden model (or an accelerator that equals it). Drop-in for
// cv::ORB wherever code holds a cv::Ptr<cv::Feature2D>: same parameters (the supported subset), same keypoint
// fields, 32-byte CV_8U descriptors for NORM_HAMMING.
//
// Keypoints: pt in level-0 pixels (level x, y times (float)1.2^octave), octave = level, size = 31 * scale,
// angle = centre of the 5.625-degree angle bin, response = the integer Harris score as cv::ORB's float scale
// (HarrisScoreToResponse), class_id -1. Order: level ascending, raster order within a level.
// compute() on given keypoints: level = octave, position cvRound(pt / scale), angle quantised to the nearest bin
// (an angle < 0, as FAST keypoints have, means "not set" and is measured from the image instead); keypoints whose
// patch leaves their level are removed, like cv::ORB does.
class Orb : public cv::Feature2D {
 public:
  // Where it runs: options.accel, or `accelerator` (shared with a pipeline's other kernels) when one is given;
  // OrbBackend::Create says how.
  explicit Orb(const OrbOptions& options, std::shared_ptr<accel::Accelerator> accelerator = {});

  // cv::ORB::create's signature; scoreType must be cv::ORB::HARRIS_SCORE. `backend` is auto | board | sim | off
  // (sw is off too). Throws InputError for an unsupported parameter; an absent accelerator is a warning and the
  // golden model.
  static cv::Ptr<Orb> create(int nfeatures = 500, float scaleFactor = 1.2f, int nlevels = 8, int edgeThreshold = 31,
                             int firstLevel = 0, int WTA_K = 2, cv::ORB::ScoreType scoreType = cv::ORB::HARRIS_SCORE,
                             int patchSize = 31, int fastThreshold = 20, const std::string& backend = "auto");
  static cv::Ptr<Orb> create(const OrbOptions& options, std::shared_ptr<accel::Accelerator> accelerator = {});

  void detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                        cv::OutputArray descriptors, bool useProvidedKeypoints = false) override;

  int descriptorSize() const override { return 32; }
  int descriptorType() const override { return CV_8U; }
  int defaultNorm() const override { return cv::NORM_HAMMING; }
  cv::String getDefaultName() const override { return "Feature2D.covis.ORB"; }
  bool empty() const override { return false; }

  const OrbOptions& options() const { return options_; }
  std::string backendName() const { return backend_->Name(); }

  // The golden output of the last detect/compute call (integer fields), for tests and the cosimulation.
  const OrbFeatures& lastFeatures() const { return last_; }

  // What the last detect/compute call cost: backend "sim" / "board" with fabric cycles and per-level phases
  // (level<k>.stream, .harris, .describe) when it ran on the ORB IPs, "software" otherwise.
  AccelRunStats last_run() const { return backend_->LastRun(); }
  OrbBackend& backend() { return *backend_; }

 private:
  OrbOptions options_;
  std::unique_ptr<OrbBackend> backend_;
  OrbFeatures last_;
};

// Conversions at the API boundary.
cv::KeyPoint ToCvKeyPoint(const OrbKeypoint& kp, const OrbOptions& options);
OrbKeypoint FromCvKeyPoint(const cv::KeyPoint& kp, const OrbOptions& options);  // angle_bin -1 if angle < 0

}  // namespace covis
