#include "sw/orb/orb_backend.h"

#include "sw/orb/orb_accel_engine.h"

namespace covis {
namespace {

class SoftwareOrbBackend : public OrbBackend {
 public:
  explicit SoftwareOrbBackend(const OrbOptions& options) : options_(options) {}
  std::string Name() const override { return "sw"; }
  OrbFeatures Extract(const cv::Mat& gray, const cv::Mat& mask) override {
    return ExtractOrbGolden(gray, mask, options_);
  }
  OrbFeatures Describe(const cv::Mat& gray, const std::vector<OrbKeypoint>& keypoints) override {
    return DescribeOrbGolden(gray, keypoints, options_);
  }

 private:
  OrbOptions options_;
};

}  // namespace

std::unique_ptr<OrbBackend> OrbBackend::Create(const OrbOptions& options,
                                               std::shared_ptr<accel::Accelerator> accelerator) {
  options.Check();
  const accel::Backend where = accelerator ? accelerator->options().backend : options.accel.backend;
  if (where == accel::Backend::kOff) return std::make_unique<SoftwareOrbBackend>(options);
  if (!accelerator) accelerator = accel::Accelerator::Create(options.accel);
  return std::make_unique<OrbAccelEngine>(options, std::move(accelerator));
}

}  // namespace covis
