#include "sw/orb/orb_backend.h"

#include <atomic>
#include <iostream>
#include <mutex>

#include "sw/core/error.h"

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

std::mutex& RegistryMutex() {
  static std::mutex mutex;
  return mutex;
}

OrbAcceleratorFactory& Registered() {
  static OrbAcceleratorFactory factory;
  return factory;
}

OrbAcceleratorFactory Find() {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  return Registered();
}

}  // namespace

void RegisterOrbAccelerator(OrbAcceleratorFactory factory) {
  std::lock_guard<std::mutex> lock(RegistryMutex());
  Registered() = std::move(factory);
}

bool OrbAcceleratorRegistered() { return static_cast<bool>(Find()); }

std::unique_ptr<OrbBackend> OrbBackend::Create(const OrbOptions& options) {
  options.Check();
  const OrbAcceleratorFactory accelerator = Find();
  switch (options.backend) {
    case OrbBackendKind::kSw:
      return std::make_unique<SoftwareOrbBackend>(options);
    case OrbBackendKind::kBoard:
    case OrbBackendKind::kSim:
      if (accelerator) return accelerator(options);
      throw DeviceError(std::string("ORB accelerator not available: backend '") + OrbBackendName(options.backend) +
                        "' needs the ORB driver (drivers/orb), which this program was not linked with; "
                        "use backend sw or auto");
    case OrbBackendKind::kAuto: {
      if (accelerator) return accelerator(options);
      static std::atomic<bool> logged{false};
      if (!logged.exchange(true)) {
        std::clog << "covis::Orb: this program has no ORB driver linked, using the software backend\n";
      }
      return std::make_unique<SoftwareOrbBackend>(options);
    }
  }
  throw InputError("unknown ORB backend");
}

}  // namespace covis
