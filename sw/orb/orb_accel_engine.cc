#include "sw/orb/orb_accel_engine.h"

#include <mutex>
#include <utility>

namespace covis {

accel::KernelSite OrbKernelSite() { return accel::KernelSite{"ORB", "ORB", "orb_level_accel", "orb"}; }

OrbAccelEngine::OrbAccelEngine(const OrbOptions& options, std::shared_ptr<accel::Accelerator> accelerator)
    : options_(options), fallback_(std::move(accelerator), OrbKernelSite()) {
  options_.Check();
  platform_ = fallback_.Platform();  // a board asked for and absent: the DeviceError, or under auto the warning
  OpenDriver();
}

void OrbAccelEngine::OpenDriver() {
  if (!platform_) return;
  driver_.reset();
  open_error_.clear();
  driver_faults_ = fallback_.faults();
  drivers::OrbDriverOptions driver_options;
  driver_options.level_device = OrbKernelSite().device;
  driver_options.timeout = fallback_.accelerator()->options().timeout;
  try {
    std::lock_guard<std::recursive_mutex> lock(fallback_.accelerator()->fabric_mutex());
    driver_ = std::make_unique<drivers::OrbDriver>(*platform_, driver_options);
    fallback_.set_soft_reset([driver = driver_.get()] { driver->SoftReset(); },
                             "interrupts acknowledged (no reset line)");
  } catch (const DeviceError& e) {
    open_error_ = e.what();
  }
}

OrbAccelEngine::~OrbAccelEngine() = default;

bool OrbAccelEngine::accelerated() const {
  return driver_ != nullptr && !fallback_.accelerator()->GaveUp(OrbKernelSite().kernel);
}

std::string OrbAccelEngine::Name() const {
  if (!extracted_) return accelerated() ? platform_->name() : "sw";
  return fallback_.last_backend() == "software" ? "sw" : fallback_.last_backend();
}

OrbFeatures OrbAccelEngine::Extract(const cv::Mat& gray, const cv::Mat& mask) {
  extracted_ = true;
  described_in_software_ = false;
  if (driver_faults_ != fallback_.faults() && !fallback_.accelerator()->GaveUp(OrbKernelSite().kernel)) OpenDriver();
  return fallback_.Run(
      [&](drivers::Platform& platform) {
        if (!driver_) {
          throw DeviceError(open_error_.empty() ? "ORB driver not open on " + platform.name() : open_error_);
        }
        const auto before = platform.Counters();
        OrbRunStats run;
        OrbFeatures features = RunOrbFrame(*driver_, gray, mask, options_, &run);
        if (const auto after = platform.Counters(); after && before) {
          run.cycles = after->cycles - before->cycles;
          run.clock_hz = after->clock_hz;
          run.wall_seconds = after->wall_seconds - before->wall_seconds;
        }
        last_frame_ = std::move(run);
        return features;
      },
      [&] {
        last_frame_ = OrbRunStats{};
        return ExtractOrbGolden(gray, mask, options_);
      });
}

OrbFeatures OrbAccelEngine::Describe(const cv::Mat& gray, const std::vector<OrbKeypoint>& keypoints) {
  described_in_software_ = true;
  return DescribeOrbGolden(gray, keypoints, options_);
}

AccelRunStats OrbAccelEngine::LastRun() const {
  if (described_in_software_ || !extracted_) return AccelRunStats{};
  if (fallback_.last_backend() == "software") return AccelRunStats{};
  AccelRunStats s = fallback_.LastRun();
  s.fabric_cycles = last_frame_.cycles;
  s.clock_hz = last_frame_.clock_hz;
  for (size_t k = 0; k < last_frame_.levels.size(); ++k) {
    const OrbLevelRun& l = last_frame_.levels[k];
    const std::string name = "level" + std::to_string(k);
    s.phases.emplace_back(name + ".stream", l.stream_cycles);
    s.phases.emplace_back(name + ".harris", l.harris_cycles);
    s.phases.emplace_back(name + ".describe", l.describe_cycles);
  }
  return s;
}

}  // namespace covis
