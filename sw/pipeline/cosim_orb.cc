#include "sw/pipeline/cosim_orb.h"

#include <cstring>
#include <iostream>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "sw/accel/accelerator.h"
#include "sw/core/error.h"
#include "sw/fast/fast9.h"
#include "sw/fast/fast_accel_engine.h"
#include "sw/fast/fast_detector.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/steered_brief.h"

namespace covis::pipeline {
namespace {

std::string Describe(const OrbKeypoint& k) {
  std::ostringstream o;
  o << "level " << k.level << " (" << k.x << ", " << k.y << ") fast " << int(k.fast_score) << " harris " << k.harris
    << " angle bin " << k.angle_bin;
  return o.str();
}

// The first difference between two feature sets, or "" when they are equal.
std::string CompareFeatures(const OrbFeatures& hw, const OrbFeatures& golden) {
  if (hw.keypoints.size() != golden.keypoints.size()) {
    return std::to_string(hw.keypoints.size()) + " keypoints, golden " + std::to_string(golden.keypoints.size());
  }
  for (size_t i = 0; i < hw.keypoints.size(); ++i) {
    if (!(hw.keypoints[i] == golden.keypoints[i])) {
      return "keypoint " + std::to_string(i) + ": " + Describe(hw.keypoints[i]) + ", golden " + Describe(golden.keypoints[i]);
    }
  }
  if (hw.descriptors.size() != golden.descriptors.size() || hw.descriptors.type() != golden.descriptors.type()) {
    return "descriptor matrix shape differs";
  }
  for (int r = 0; r < hw.descriptors.rows; ++r) {
    if (std::memcmp(hw.descriptors.ptr(r), golden.descriptors.ptr(r), static_cast<size_t>(hw.descriptors.cols)) != 0) {
      return "descriptor of keypoint " + std::to_string(r) + " (" + Describe(hw.keypoints[r]) + ")";
    }
  }
  return "";
}

}  // namespace

DetectorHardware ParseDetectorHardware(const std::string& name) {
  if (name == "auto") return DetectorHardware::kAuto;
  if (name == "orb") return DetectorHardware::kOrbIp;
  if (name == "fast") return DetectorHardware::kFastIp;
  throw InputError("detector hardware '" + name + "': expected auto, orb or fast");
}

CosimOrb::CosimOrb(const OrbOptions& options, std::shared_ptr<accel::Accelerator> accelerator, DetectorHardware which)
    : options_(options) {
  const accel::Backend backend = accelerator ? accelerator->options().backend : accel::Backend::kOff;
  if (backend != accel::Backend::kSim && backend != accel::Backend::kBoard) {
    throw InputError(std::string("cosim ORB: --accel ") + accel::BackendName(backend) +
                     " has no hardware to check; use sim (the twin) or board");
  }
  options_.accel.backend = accel::Backend::kOff;
  options_.Check();
  backend_name_ = accel::BackendName(backend);
  OrbOptions hw = options_;
  hw.accel = accelerator->options();
  std::string why = "not asked for";
  if (which != DetectorHardware::kFastIp) {
    try {
      orb_hw_ = Orb::create(hw, accelerator);
      if (which == DetectorHardware::kAuto) {
        // An accelerator that is linked but cannot run here (no twin top, no bitstream) shows up only at the first
        // extraction; probe on a small generated image. A probe that runs but differs is a mismatch, not a reason
        // to fall back: it goes through the same check as every frame.
        cv::Mat probe(120, 160, CV_8UC1);
        cv::randu(probe, 0, 256);
        cv::GaussianBlur(probe, probe, cv::Size(5, 5), 1.5);
        std::vector<cv::KeyPoint> k;
        cv::Mat d;
        orb_hw_->detectAndCompute(probe, cv::noArray(), k, d, false);
        // A driver that fell back to software (no twin top, a device fault) answers with the golden result.
        const AccelRunStats probe_run = orb_hw_->last_run();
        if (probe_run.backend != backend_name_) {
          throw DeviceError("the probe extraction ran on '" + probe_run.backend + "', not " + backend_name_);
        }
        const std::string diff = CompareFeatures(orb_hw_->lastFeatures(), ExtractOrbGolden(probe, cv::Mat(), options_));
        if (!diff.empty()) throw CosimMismatch("cosim ORB: probe image: the ORB accelerator differs from the golden model: " + diff);
      }
    } catch (const CosimMismatch&) {
      throw;
    } catch (const std::exception& e) {
      if (which == DetectorHardware::kOrbIp) throw DeviceError(std::string("cosim ORB: ORB accelerator: ") + e.what());
      orb_hw_.release();
      why = e.what();
    }
  }
  if (orb_hw_) {
    hardware_ = "ORB accelerator (" + backend_name_ + "): pyramid, FAST, Harris, orientation and rBRIEF on the fabric";
  } else {
    FastDetectorOptions fast;
    fast.fast.threshold = options_.fast_threshold;
    fast.accel = accelerator->options();
    fast_accelerator_ = accelerator;
    fast_hw_ = FastDetector::Create(fast, fast_accelerator_);
    hardware_ = "FAST-9 + NMS of every pyramid level on the FAST IP (" + backend_name_ +
                "); pyramid, selection, orientation and rBRIEF in software (no ORB accelerator: " + why + ")";
  }
}

CosimOrb::~CosimOrb() = default;

drivers::Platform* CosimOrb::fast_platform() {
  if (!fast_accelerator_) return nullptr;
  std::string why;
  return fast_accelerator_->PlatformFor(FastKernelSite(), &why);
}

OrbFeatures CosimOrb::ExtractWithFastIp(const cv::Mat& gray, const cv::Mat& mask) {
  // The golden model's phases with the detect phase replaced by the IP; the replaced phase is compared level by
  // level, the rest is the golden code itself.
  const std::vector<cv::Mat> pyramid = BuildOrbPyramid(gray, options_);
  const std::vector<cv::Mat> masks = BuildOrbMaskPyramid(mask, options_);
  const std::vector<int> budgets = OrbLevelBudgets(options_);
  const int edge = options_.edge_threshold;
  OrbFeatures out;
  std::vector<int> level_begin(pyramid.size() + 1, 0);
  for (size_t level = 0; level < pyramid.size(); ++level) {
    const cv::Mat& image = pyramid[level];
    const cv::Mat level_mask = masks.empty() ? cv::Mat() : masks[level];
    std::vector<FastCorner> kept;
    if (image.cols > 2 * edge && image.rows > 2 * edge) {
      const std::vector<FastCorner> corners = fast_hw_->Detect(image);
      const AccelRunStats run = fast_hw_->last_run();
      if (run.backend != backend_name_) {
        throw CosimMismatch("cosim ORB: level " + std::to_string(level) + " ran on '" + run.backend +
                            "', not the FAST IP (" + fast_hw_->last_fallback_reason() + ")");
      }
      last_run_.fabric_cycles += run.fabric_cycles;
      last_run_.clock_hz = run.clock_hz;
      last_run_.phases.emplace_back("level" + std::to_string(level) + ".fast", run.fabric_cycles);
      for (const FastCorner& c : corners) {
        if (c.x < edge || c.x >= image.cols - edge || c.y < edge || c.y >= image.rows - edge) continue;
        if (!level_mask.empty() && level_mask.at<uint8_t>(c.y, c.x) == 0) continue;
        kept.push_back(c);
      }
      const std::vector<FastCorner> golden = DetectOrbLevelCorners(image, level_mask, options_);
      if (kept != golden) {
        size_t i = 0;
        while (i < kept.size() && i < golden.size() && kept[i] == golden[i]) ++i;
        std::ostringstream o;
        o << "cosim ORB: FAST IP corners of pyramid level " << level << " (" << image.cols << "x" << image.rows
          << ") differ from the golden model: " << kept.size() << " vs " << golden.size() << " corners, first difference at #"
          << i;
        if (i < kept.size()) o << " IP (" << kept[i].x << ", " << kept[i].y << ", " << int(kept[i].score) << ")";
        if (i < golden.size()) o << " golden (" << golden[i].x << ", " << golden[i].y << ", " << int(golden[i].score) << ")";
        throw CosimMismatch(o.str());
      }
      totals_.items += golden.size();
    }
    std::vector<OrbKeypoint> kps = SelectOrbLevelKeypoints(image, static_cast<int>(level), kept, budgets[level]);
    OrientOrbKeypoints(image, &kps);
    out.keypoints.insert(out.keypoints.end(), kps.begin(), kps.end());
    level_begin[level + 1] = static_cast<int>(out.keypoints.size());
  }
  out.descriptors.create(static_cast<int>(out.keypoints.size()), kOrbDescriptorBytes, CV_8UC1);
  for (size_t level = 0; level < pyramid.size(); ++level) {
    if (level_begin[level] == level_begin[level + 1]) continue;
    DescribeOrbKeypoints(GaussianBlur7(pyramid[level]), out.keypoints, level_begin[level], level_begin[level + 1],
                         &out.descriptors);
  }
  return out;
}

void CosimOrb::detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                                cv::OutputArray descriptors, bool useProvidedKeypoints) {
  if (useProvidedKeypoints) throw InputError("cosim ORB: describing given keypoints is not supported");
  const cv::Mat gray = image.getMat();
  const cv::Mat m = mask.getMat();
  last_run_ = AccelRunStats{};
  last_run_.backend = backend_name_;
  OrbFeatures features;
  if (orb_hw_) {
    std::vector<cv::KeyPoint> kps;
    cv::Mat desc;
    orb_hw_->detectAndCompute(gray, m, kps, desc, false);
    last_run_ = orb_hw_->last_run();
    if (last_run_.backend != backend_name_) {
      throw CosimMismatch("cosim ORB: the ORB accelerator call ran on '" + last_run_.backend + "', not " + backend_name_);
    }
    features = orb_hw_->lastFeatures();
    const OrbFeatures golden = ExtractOrbGolden(gray, m, options_);
    const std::string diff = CompareFeatures(features, golden);
    if (!diff.empty()) throw CosimMismatch("cosim ORB: the ORB accelerator differs from the golden model: " + diff);
    totals_.items += golden.keypoints.size();
  } else {
    features = ExtractWithFastIp(gray, m);
  }
  ++totals_.calls;
  totals_.fabric_cycles += last_run_.fabric_cycles;
  if (last_run_.clock_hz > 0) totals_.clock_hz = last_run_.clock_hz;
  keypoints.clear();
  keypoints.reserve(features.keypoints.size());
  for (const OrbKeypoint& k : features.keypoints) keypoints.push_back(ToCvKeyPoint(k, options_));
  features.descriptors.copyTo(descriptors);
}

}  // namespace covis::pipeline
