#pragma once
// Experiment only (KITTI rotation error): the golden model with a finer integer angle quantiser. Keypoints,
// moments and the blurred levels are the golden model's; only the angle rule and the rotated-test table change:
// `bins` (a multiple of 8, >= 64) bins centred on k * 360 / bins degrees, found with the contract's own integer
// scheme (fold into the first octant, compare |m01'| * 2^43 against |m10'| * tan(boundary) in Q43 for the bins / 8
// in-octant boundaries, unfold), and the learned pattern rotated to every bin centre with half-to-even rounding.
// With bins = 64 it reproduces the contract bit for bit (orb_kitti_protocol checks that before it uses the arm).
// The contract (sw/orb/orientation.h, hls/orb, hw/ip/orb) is untouched.

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/features2d.hpp>

#include "sw/core/error.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/orb.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/steered_brief.h"

namespace covis::bench {

class FineAngleQuantizer {
 public:
  explicit FineAngleQuantizer(int bins) : bins_(bins) {
    if (bins < 64 || bins % 8 != 0 || bins > 4096) {
      throw InputError("fine angle quantiser: bins must be a multiple of 8 in [64, 4096], got " +
                       std::to_string(bins));
    }
    for (int i = 0; i < bins / 8; ++i) {
      const long double deg = (i + 0.5L) * 360.0L / bins;
      tan_q43_.push_back(static_cast<uint64_t>(std::nearbyint(std::tan(deg * M_PIl / 180.0L) * 0x1p43L)));
    }
  }
  int bins() const { return bins_; }
  int operator()(int32_t m10, int32_t m01) const {
    uint64_t ax = static_cast<uint64_t>(std::llabs(m10));
    uint64_t ay = static_cast<uint64_t>(std::llabs(m01));
    const bool swapped = ay > ax;
    if (swapped) std::swap(ax, ay);
    const int quadrant = bins_ / 4;
    int t = 0;
    for (uint64_t tq : tan_q43_) t += (ay << 43) > ax * tq ? 1 : 0;
    int bin = swapped ? quadrant - t : t;
    if (m10 < 0) bin = 2 * quadrant - bin;
    if (m01 < 0) bin = (bins_ - bin) % bins_;
    return bin % bins_;
  }
  // Bits of the tangent table and the number of comparators: what a hardware quantiser of this size would hold.
  size_t boundaries() const { return tan_q43_.size(); }

 private:
  int bins_;
  std::vector<uint64_t> tan_q43_;
};

class FineAngleOrb : public cv::Feature2D {
 public:
  FineAngleOrb(int nfeatures, int bins) : quantize_(bins), table_(static_cast<size_t>(bins)) {
    options_.nfeatures = nfeatures;
    options_.Check();
    for (int bin = 0; bin < bins; ++bin) {
      double c = std::cos(bin * (2.0 * M_PI / bins)), s = std::sin(bin * (2.0 * M_PI / bins));
      if (bin % (bins / 4) == 0) {  // quarter turns exact, as the contract's table
        const int q = bin / (bins / 4);
        c = (q == 0) ? 1 : (q == 2) ? -1 : 0;
        s = (q == 1) ? 1 : (q == 3) ? -1 : 0;
      }
      for (int i = 0; i < 256; ++i) {
        const int8_t* p = kOrbLearnedPattern[i];
        SteeredTest& t = table_[static_cast<size_t>(bin)][static_cast<size_t>(i)];
        t.dx1 = static_cast<int8_t>(std::nearbyint(p[0] * c - p[1] * s));
        t.dy1 = static_cast<int8_t>(std::nearbyint(p[0] * s + p[1] * c));
        t.dx2 = static_cast<int8_t>(std::nearbyint(p[2] * c - p[3] * s));
        t.dy2 = static_cast<int8_t>(std::nearbyint(p[2] * s + p[3] * c));
      }
    }
  }

  void detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                        cv::OutputArray descriptors, bool use_provided) override {
    if (use_provided) throw InputError("FineAngleOrb: provided keypoints are not supported");
    const cv::Mat gray = image.getMat();
    const OrbFeatures f = ExtractOrbGolden(gray, mask.getMat(), options_);
    const auto pyramid = BuildOrbPyramid(gray, options_);
    std::vector<cv::Mat> blurred(pyramid.size());
    keypoints.clear();
    cv::Mat out(static_cast<int>(f.keypoints.size()), kOrbDescriptorBytes, CV_8UC1);
    for (size_t k = 0; k < f.keypoints.size(); ++k) {
      const OrbKeypoint& kp = f.keypoints[k];
      const int bin = quantize_(kp.moments.m10, kp.moments.m01);
      cv::KeyPoint cv_kp = ToCvKeyPoint(kp, options_);
      cv_kp.angle = static_cast<float>(bin * (360.0 / quantize_.bins()));
      keypoints.push_back(cv_kp);
      if (blurred[kp.level].empty()) blurred[kp.level] = GaussianBlur7(pyramid[kp.level]);
      const cv::Mat& b = blurred[kp.level];
      const SteeredPattern& tests = table_[static_cast<size_t>(bin)];
      uint8_t* d = out.ptr<uint8_t>(static_cast<int>(k));
      for (int byte = 0; byte < kOrbDescriptorBytes; ++byte) {
        uint32_t v = 0;
        for (int j = 0; j < 8; ++j) {
          const SteeredTest& t = tests[static_cast<size_t>(8 * byte + j)];
          v |= static_cast<uint32_t>(b.at<uint8_t>(kp.y + t.dy1, kp.x + t.dx1) <
                                     b.at<uint8_t>(kp.y + t.dy2, kp.x + t.dx2))
               << j;
        }
        d[byte] = static_cast<uint8_t>(v);
      }
    }
    out.copyTo(descriptors);
  }
  int descriptorSize() const override { return kOrbDescriptorBytes; }
  int descriptorType() const override { return CV_8U; }
  int defaultNorm() const override { return cv::NORM_HAMMING; }

 private:
  OrbOptions options_;
  FineAngleQuantizer quantize_;
  std::vector<SteeredPattern> table_;
};

}  // namespace covis::bench
