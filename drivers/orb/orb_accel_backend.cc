#include "drivers/orb/orb_accel_backend.h"

namespace covis::drivers {
namespace {

class AcceleratedOrbBackend final : public OrbBackend {
 public:
  AcceleratedOrbBackend(const OrbOptions& options, const AccelOptions& accel) : options_(options), orb_(accel) {}

  std::string Name() const override {
    if (orb_.last_backend().empty()) return orb_.accelerated() ? AccelBackendName(OrbAccelBackend(options_.backend)) : "sw";
    return orb_.last_backend() == "software" ? "sw" : orb_.last_backend();
  }

  OrbFeatures Extract(const cv::Mat& gray, const cv::Mat& mask) override {
    described_in_software_ = false;
    return orb_.Extract(gray, mask, options_);
  }

  // The patch IP measures each keypoint's angle itself; a caller's angles cannot be fed to it, so descriptors of
  // given keypoints come from the golden model.
  OrbFeatures Describe(const cv::Mat& gray, const std::vector<OrbKeypoint>& keypoints) override {
    described_in_software_ = true;
    return DescribeOrbGolden(gray, keypoints, options_);
  }

  AccelRunStats LastRun() const override { return described_in_software_ ? AccelRunStats{} : orb_.last_run(); }

  AcceleratedOrb& orb() { return orb_; }

 private:
  OrbOptions options_;
  AcceleratedOrb orb_;
  bool described_in_software_ = false;
};

}  // namespace

AccelBackend OrbAccelBackend(OrbBackendKind kind) {
  switch (kind) {
    case OrbBackendKind::kAuto: return AccelBackend::kAuto;
    case OrbBackendKind::kBoard: return AccelBackend::kBoard;
    case OrbBackendKind::kSim: return AccelBackend::kSim;
    case OrbBackendKind::kSw: return AccelBackend::kOff;
  }
  return AccelBackend::kOff;
}

std::unique_ptr<OrbBackend> CreateAcceleratedOrbBackend(const OrbOptions& options, const AccelOptions& accel) {
  options.Check();
  AccelOptions a = accel;
  a.backend = OrbAccelBackend(options.backend);
  return std::make_unique<AcceleratedOrbBackend>(options, a);
}

std::unique_ptr<OrbBackend> CreateAcceleratedOrbBackend(const OrbOptions& options) {
  return CreateAcceleratedOrbBackend(options, DefaultAccelOptions());
}

AcceleratedOrb* AcceleratedOrbOf(OrbBackend& backend) {
  auto* accelerated = dynamic_cast<AcceleratedOrbBackend*>(&backend);
  return accelerated ? &accelerated->orb() : nullptr;
}

}  // namespace covis::drivers
