// The covis::Matcher backends of the correspondence search: "exact" (the exact software engine, bf) and "accel"
// (the match accelerator: its Verilator twin, or the board). Both search SHOT352 quantised to u8 as the matcher
// quantises for every exact engine, so the accelerator must reproduce the exact software correspondences row for
// row; the accelerated search reports the fabric cycles the Matcher read from the twin.
#include <opencv2/core.hpp>

#include "sw/accel/accelerator.h"
#include "sw/core/error.h"
#include "sw/match/matcher.h"
#include "sw/recognize/correspondence_search.h"

namespace covis {
namespace {

match::MatcherOptions ShotMatcherOptions(const accel::AccelOptions& accel) {
  match::MatcherOptions o;
  o.accel = accel;
  o.search = match::SoftwareSearch::kBf;
  o.norm = cv::NORM_L2SQR;
  o.max_k = 1;
  return o;
}

class MatcherSearch final : public CorrespondenceSearch {
 public:
  // One matcher, and so one accelerator, for every Nearest() of this search.
  explicit MatcherSearch(const accel::AccelOptions& accel) : matcher_(ShotMatcherOptions(accel)) {}

  std::string Name() const override {
    return software() ? "exact" : "accel:" + match::BackendName(matcher_.options());
  }

  std::vector<DescriptorMatch> Nearest(const cv::Mat& model, const cv::Mat& scene) override {
    std::vector<DescriptorMatch> out;
    last_run_ = AccelRunStats{};
    if (model.rows == 0 || scene.rows == 0) return out;
    matcher_.clear();
    matcher_.add(std::vector<cv::Mat>{model});
    matcher_.train();
    std::vector<std::vector<cv::DMatch>> knn;
    matcher_.knnMatch(scene, knn, 1);
    last_run_ = matcher_.last_run();
    const accel::Backend backend = matcher_.options().accel.backend;
    if ((backend == accel::Backend::kSim || backend == accel::Backend::kBoard) && !last_run_.ran_on_fabric()) {
      throw DeviceError("correspondence search: the " + match::BackendName(matcher_.options()) + " matcher ran on '" +
                        last_run_.backend + "'");
    }
    out.reserve(knn.size());
    for (const auto& list : knn)
      if (!list.empty()) out.push_back({list[0].queryIdx, list[0].trainIdx, list[0].distance});
    return out;
  }

  std::optional<double> LastFabricMs() const override {
    if (!last_run_.ran_on_fabric() || last_run_.clock_hz <= 0) return std::nullopt;
    return last_run_.fabric_seconds() * 1e3;
  }
  std::optional<double> FabricClockMhz() const override {
    if (!last_run_.ran_on_fabric() || last_run_.clock_hz <= 0) return std::nullopt;
    return last_run_.clock_hz / 1e6;
  }
  std::optional<AccelRunStats> LastRun() const override { return last_run_; }

 private:
  bool software() const { return matcher_.options().accel.backend == accel::Backend::kOff; }

  match::Matcher matcher_;
  AccelRunStats last_run_;
};

}  // namespace

std::unique_ptr<CorrespondenceSearch> CreateExactMatcherSearch() {
  accel::AccelOptions off;
  off.backend = accel::Backend::kOff;
  return std::make_unique<MatcherSearch>(off);
}

std::unique_ptr<CorrespondenceSearch> CreateAcceleratedMatcherSearch(const accel::AccelOptions& accel) {
  if (accel.backend == accel::Backend::kOff) {
    throw InputError("accelerated correspondence search: expected --accel sim, board or auto, got off");
  }
  return std::make_unique<MatcherSearch>(accel);
}

}  // namespace covis
