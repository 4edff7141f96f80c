// The covis::Matcher backends of the correspondence search: "exact" (the exact software engine, bf) and "accel"
// (the match accelerator: its Verilator twin, or the board). Both search SHOT352 quantised to u8 as the matcher
// quantises for every exact engine, so the accelerator must reproduce the exact software correspondences row for
// row; the accelerated search reports the fabric cycles the Matcher read from the twin.
#include <opencv2/core.hpp>

#include "sw/core/error.h"
#include "sw/match/matcher.h"
#include "sw/recognize/correspondence_search.h"

namespace covis {
namespace {

class MatcherSearch final : public CorrespondenceSearch {
 public:
  explicit MatcherSearch(match::MatcherBackend backend) : backend_(backend) {}
  std::string Name() const override {
    return backend_ == match::MatcherBackend::kBf ? "exact" : "accel:" + match::BackendName(backend_);
  }

  std::vector<DescriptorMatch> Nearest(const cv::Mat& model, const cv::Mat& scene) override {
    std::vector<DescriptorMatch> out;
    last_run_ = AccelRunStats{};
    if (model.rows == 0 || scene.rows == 0) return out;
    match::MatcherOptions o;
    o.backend = backend_;
    o.norm = cv::NORM_L2SQR;
    o.max_k = 1;
    match::Matcher matcher(o);
    matcher.add(std::vector<cv::Mat>{model});
    matcher.train();
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(scene, knn, 1);
    last_run_ = matcher.last_run();
    if (backend_ != match::MatcherBackend::kBf && backend_ != match::MatcherBackend::kAuto && !last_run_.ran_on_fabric()) {
      throw DeviceError("correspondence search: the " + match::BackendName(backend_) + " matcher ran on '" +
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
  match::MatcherBackend backend_;
  AccelRunStats last_run_;
};

}  // namespace

std::unique_ptr<CorrespondenceSearch> CreateExactMatcherSearch() {
  return std::make_unique<MatcherSearch>(match::MatcherBackend::kBf);
}

std::unique_ptr<CorrespondenceSearch> CreateAcceleratedMatcherSearch(const std::string& backend) {
  if (backend != "sim" && backend != "board" && backend != "auto") {
    throw InputError("accelerated correspondence search '" + backend + "': expected sim, board or auto");
  }
  return std::make_unique<MatcherSearch>(match::ParseBackend(backend));
}

}  // namespace covis
