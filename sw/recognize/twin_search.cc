// "accel": correspondence search on the match_accel twin, with its cycle count as simulated fabric time.
#include "sw/recognize/twin_search.h"

#include <string>

#include "sim/match/match_twin.h"
#include "sw/core/error.h"
#include "sw/match/quantize.h"

namespace covis {
namespace {

match::DescriptorView View(const cv::Mat& u8) {
  return match::DescriptorView{u8.data, u8.rows, u8.cols, u8.step[0]};
}

class TwinSearch final : public CorrespondenceSearch {
 public:
  explicit TwinSearch(double clock_hz) : clock_hz_(clock_hz) {
    if (!(clock_hz > 0)) throw InputError("accel search: clock must be > 0 Hz");
    sim::MatchTwinOptions o;
    o.clock_hz = clock_hz;
    engine_ = std::make_unique<sim::MatchTwinEngine>(o);
  }
  std::string Name() const override { return "accel"; }

  std::vector<DescriptorMatch> Nearest(const cv::Mat& model, const cv::Mat& scene) override {
    std::vector<DescriptorMatch> out;
    last_ms_ = 0;
    if (model.rows == 0 || scene.rows == 0) return out;
    const match::QuantizeOptions q;  // covis::Matcher's default, so "exact" and "accel" search the same vectors
    const cv::Mat model_u8 = match::QuantizeU8(model, q), scene_u8 = match::QuantizeU8(scene, q);
    engine_->SetTrain(match::Metric::kSquaredL2U8, View(model_u8));
    const match::KnnResult knn = engine_->Search(View(scene_u8), 1);
    last_ms_ = engine_->LastStats().FabricSeconds(clock_hz_) * 1e3;
    const double to_float = 1.0 / (q.scale * q.scale);
    for (int i = 0; i < knn.queries; ++i) {
      const match::KnnEntry& e = knn.At(i, 0);
      if (e.train == match::kNoNeighbour) continue;
      out.push_back({i, e.train, static_cast<float>(e.distance * to_float)});
    }
    return out;
  }
  std::optional<double> LastFabricMs() const override { return last_ms_; }
  std::optional<double> FabricClockMhz() const override { return clock_hz_ / 1e6; }

 private:
  double clock_hz_;
  double last_ms_ = 0;
  std::unique_ptr<sim::MatchTwinEngine> engine_;
};

const CorrespondenceSearchRegistration kRegisterAccel("accel", [] { return CreateTwinSearch(); });

}  // namespace

std::unique_ptr<CorrespondenceSearch> CreateTwinSearch(double clock_hz) { return std::make_unique<TwinSearch>(clock_hz); }

}  // namespace covis
