// The "exact" backend: covis::Matcher's exact software engine (bf) on SHOT352 quantised to u8 as the matcher
// quantises for every exact engine, so its correspondences are those the accelerator must reproduce.
#include <opencv2/core.hpp>

#include "sw/core/error.h"
#include "sw/match/matcher.h"
#include "sw/recognize/correspondence_search.h"

namespace covis {
namespace {

class MatcherSearch final : public CorrespondenceSearch {
 public:
  std::string Name() const override { return "exact"; }

  std::vector<DescriptorMatch> Nearest(const cv::Mat& model, const cv::Mat& scene) override {
    std::vector<DescriptorMatch> out;
    if (model.rows == 0 || scene.rows == 0) return out;
    match::MatcherOptions o;
    o.backend = match::MatcherBackend::kBf;
    o.norm = cv::NORM_L2SQR;
    match::Matcher matcher(o);
    matcher.add(std::vector<cv::Mat>{model});
    matcher.train();
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(scene, knn, 1);
    out.reserve(knn.size());
    for (const auto& list : knn)
      if (!list.empty()) out.push_back({list[0].queryIdx, list[0].trainIdx, list[0].distance});
    return out;
  }
};

}  // namespace

std::unique_ptr<CorrespondenceSearch> CreateExactMatcherSearch() { return std::make_unique<MatcherSearch>(); }

}  // namespace covis
