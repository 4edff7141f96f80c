#pragma once
// The diagnostic extractor of the ORB quality experiments: cv::ORB itself, optionally with its angles rounded to
// `bins` equally spaced bin centres before it computes the descriptors. With cv::ORB's own keypoints and blur this
// isolates what an angle quantiser alone costs.

#include <cmath>
#include <vector>

#include <opencv2/features2d.hpp>

namespace covis::bench {

class CvOrbBinned : public cv::Feature2D {
 public:
  CvOrbBinned(int nfeatures, int bins) : orb_(cv::ORB::create(nfeatures)), bins_(bins) {}
  void detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                        cv::OutputArray descriptors, bool) override {
    orb_->detect(image, keypoints, mask);
    if (bins_ > 0) {
      const double step = 360.0 / bins_;
      for (auto& kp : keypoints) {
        const double b = std::fmod(std::nearbyint(kp.angle / step), bins_);
        kp.angle = static_cast<float>(b * step);
      }
    }
    orb_->compute(image, keypoints, descriptors);
  }
  int descriptorSize() const override { return 32; }
  int descriptorType() const override { return CV_8U; }
  int defaultNorm() const override { return cv::NORM_HAMMING; }

 private:
  cv::Ptr<cv::ORB> orb_;
  int bins_;  // 0: cv::ORB's own float angles
};

}  // namespace covis::bench
