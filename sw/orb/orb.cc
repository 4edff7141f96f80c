#include "sw/orb/orb.h"

#include <utility>

#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/orb/harris_score.h"
#include "sw/orb/orb_pyramid.h"

namespace covis {
namespace {

// cv::ORB's colour handling: anything that is not 8-bit single-channel goes through BGR2GRAY (BGRA2GRAY for 4
// channels). Other depths are refused with a message rather than converted with a silent scale.
cv::Mat ToGray(cv::InputArray input) {
  const cv::Mat image = input.getMat();
  if (image.empty()) throw InputError("ORB input image is empty");
  if (image.depth() != CV_8U) throw InputError("ORB input must be 8-bit, got depth " + std::to_string(image.depth()));
  cv::Mat gray;
  switch (image.channels()) {
    case 1: gray = image; break;
    case 3: cv::cvtColor(image, gray, cv::COLOR_BGR2GRAY); break;
    case 4: cv::cvtColor(image, gray, cv::COLOR_BGRA2GRAY); break;
    default: throw InputError("ORB input must have 1, 3 or 4 channels, got " + std::to_string(image.channels()));
  }
  CheckGray8(gray, "ORB input");
  return gray;
}

}  // namespace

Orb::Orb(const OrbOptions& options, std::shared_ptr<accel::Accelerator> accelerator)
    : options_(options), backend_(OrbBackend::Create(options, std::move(accelerator))) {}

cv::Ptr<Orb> Orb::create(int nfeatures, float scaleFactor, int nlevels, int edgeThreshold, int firstLevel, int WTA_K,
                         cv::ORB::ScoreType scoreType, int patchSize, int fastThreshold, const std::string& backend) {
  if (scoreType != cv::ORB::HARRIS_SCORE) throw InputError("ORB scoreType must be HARRIS_SCORE (FAST_SCORE is not supported)");
  OrbOptions options;
  options.nfeatures = nfeatures;
  options.scale_factor = scaleFactor;
  options.nlevels = nlevels;
  options.edge_threshold = edgeThreshold;
  options.first_level = firstLevel;
  options.wta_k = WTA_K;
  options.patch_size = patchSize;
  options.fast_threshold = fastThreshold;
  options.accel.backend = backend == "sw" ? accel::Backend::kOff : accel::ParseBackend(backend);
  return create(options);
}

cv::Ptr<Orb> Orb::create(const OrbOptions& options, std::shared_ptr<accel::Accelerator> accelerator) {
  return cv::makePtr<Orb>(options, std::move(accelerator));
}

cv::KeyPoint ToCvKeyPoint(const OrbKeypoint& kp, const OrbOptions& options) {
  const float scale = OrbLevelScale(options, kp.level);
  cv::KeyPoint out;
  // cv::ORB multiplies the float level position by the float scale; the same product is bit-equal here.
  out.pt = cv::Point2f(static_cast<float>(kp.x) * scale, static_cast<float>(kp.y) * scale);
  out.size = static_cast<float>(options.patch_size) * scale;
  out.angle = OrbAngleBinDegrees(kp.angle_bin);
  out.response = HarrisScoreToResponse(kp.harris);
  out.octave = kp.level;
  out.class_id = -1;
  return out;
}

OrbKeypoint FromCvKeyPoint(const cv::KeyPoint& kp, const OrbOptions& options) {
  OrbKeypoint out;
  out.level = kp.octave;
  if (kp.octave < 0 || kp.octave >= kOrbMaxLevels) {
    throw InputError("keypoint octave " + std::to_string(kp.octave) + " is outside 0..7");
  }
  if (!std::isfinite(kp.pt.x) || !std::isfinite(kp.pt.y)) throw InputError("keypoint position is not finite");
  const float inv = 1.0f / OrbLevelScale(options, kp.octave);
  out.x = cvRound(kp.pt.x * inv);
  out.y = cvRound(kp.pt.y * inv);
  out.angle_bin = kp.angle < 0 ? -1 : OrbAngleBinFromDegrees(kp.angle);
  return out;
}

void Orb::detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                           cv::OutputArray descriptors, bool useProvidedKeypoints) {
  const cv::Mat gray = ToGray(image);
  if (!useProvidedKeypoints) {
    cv::Mat mask_mat = mask.getMat();
    if (!mask_mat.empty() && mask_mat.type() != CV_8UC1) throw InputError("ORB mask must be CV_8UC1");
    last_ = backend_->Extract(gray, mask_mat);
  } else {
    std::vector<OrbKeypoint> given;
    given.reserve(keypoints.size());
    for (const cv::KeyPoint& kp : keypoints) given.push_back(FromCvKeyPoint(kp, options_));
    bool any_unset = false;
    for (const OrbKeypoint& kp : given) any_unset |= kp.angle_bin < 0;
    if (any_unset) {
      OrbOptions levels = options_;
      for (const OrbKeypoint& kp : given) levels.nlevels = std::max(levels.nlevels, kp.level + 1);
      const std::vector<cv::Mat> pyramid = BuildOrbPyramid(gray, levels);
      for (OrbKeypoint& kp : given) {
        if (kp.angle_bin >= 0) continue;
        const cv::Mat& level = pyramid[kp.level];
        // Outside the 15-px orientation disc the keypoint is dropped by Describe anyway (its reach is 18).
        if (kp.x < 15 || kp.y < 15 || kp.x >= level.cols - 15 || kp.y >= level.rows - 15) {
          kp.angle_bin = 0;
          continue;
        }
        kp.moments = IntensityMoments(level, kp.x, kp.y);
        kp.angle_bin = QuantizeOrbAngle(kp.moments.m10, kp.moments.m01);
      }
    }
    last_ = backend_->Describe(gray, given);
  }
  if (!useProvidedKeypoints) {
    keypoints.clear();
    keypoints.reserve(last_.keypoints.size());
    for (const OrbKeypoint& kp : last_.keypoints) keypoints.push_back(ToCvKeyPoint(kp, options_));
  } else {
    // Keep the caller's keypoints (their exact positions and responses) minus the ones that were dropped, with the
    // angle actually used.
    std::vector<cv::KeyPoint> kept;
    kept.reserve(last_.keypoints.size());
    size_t j = 0;
    for (size_t i = 0; i < keypoints.size() && j < last_.keypoints.size(); ++i) {
      const OrbKeypoint mine = FromCvKeyPoint(keypoints[i], options_);
      const OrbKeypoint& used = last_.keypoints[j];
      if (mine.level == used.level && mine.x == used.x && mine.y == used.y) {
        cv::KeyPoint kp = keypoints[i];
        kp.angle = OrbAngleBinDegrees(used.angle_bin);
        kept.push_back(kp);
        ++j;
      }
    }
    keypoints.swap(kept);
  }
  if (descriptors.needed()) {
    if (last_.keypoints.empty()) {
      descriptors.release();
    } else {
      last_.descriptors.copyTo(descriptors);
    }
  }
}

}  // namespace covis
