#include "sw/orb/orb_backend.h"

#include <atomic>
#include <iostream>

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

}  // namespace

std::unique_ptr<OrbBackend> OrbBackend::Create(const OrbOptions& options) {
  options.Check();
  switch (options.backend) {
    case OrbBackendKind::kSw:
      return std::make_unique<SoftwareOrbBackend>(options);
    case OrbBackendKind::kBoard:
    case OrbBackendKind::kSim:
      throw DeviceError(std::string("ORB accelerator not available: backend '") + OrbBackendName(options.backend) +
                        "' needs the ORB accelerator (board) or its Verilator twin (sim), neither is built yet; "
                        "use --backend sw or auto");
    case OrbBackendKind::kAuto: {
      static std::atomic<bool> logged{false};
      if (!logged.exchange(true)) {
        std::clog << "covis::Orb: no ORB accelerator available, using the software backend\n";
      }
      return std::make_unique<SoftwareOrbBackend>(options);
    }
  }
  throw InputError("unknown ORB backend");
}

}  // namespace covis
