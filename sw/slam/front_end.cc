#include "sw/slam/front_end.h"

#include "sw/accel/accelerator.h"
#include "sw/core/error.h"
#include "sw/match/matcher.h"
#include "sw/orb/orb.h"

namespace covis::slam {

void FrontEndOptions::Check() const {
  if (features < 50 || features > 100000) throw InputError("front end: features must be in [50, 100000]");
  if (fast_threshold < 1 || fast_threshold > 254) throw InputError("front end: fast_threshold must be in [1, 254]");
  if (levels < 1 || levels > kOrbMaxLevels) throw InputError("front end: levels must be in [1, " + std::to_string(kOrbMaxLevels) + "]");
  accel.Check();
}

FrontEnd CreateFrontEnd(const FrontEndOptions& options) {
  options.Check();
  // One accelerator for both kernels: on the board they share its DMA memory.
  const std::shared_ptr<accel::Accelerator> accelerator = accel::Accelerator::Create(options.accel);
  OrbOptions orb;
  orb.nfeatures = options.features;
  orb.nlevels = options.levels;
  orb.fast_threshold = options.fast_threshold;
  orb.accel = options.accel;
  const cv::Ptr<Orb> detector = Orb::create(orb, accelerator);

  match::MatcherOptions m;
  m.accel = options.accel;
  m.norm = cv::NORM_HAMMING;
  const cv::Ptr<match::Matcher> matcher = match::Matcher::Create(m, accelerator);

  FrontEnd fe;
  fe.accelerator = accelerator;
  fe.detector = detector;
  fe.matcher = matcher;
  fe.detector_name = "covis::Orb(" + detector->backendName() + ")";
  fe.matcher_name = "covis::Matcher(" + match::BackendName(m) + ")";
  fe.detector_run = [detector] { return detector->last_run(); };
  fe.matcher_run = [matcher] { return matcher->last_run(); };
  return fe;
}

std::vector<cv::DMatch> MatchDescriptors(cv::DescriptorMatcher& matcher, const cv::Mat& query, const cv::Mat& train,
                                         double ratio, int max_hamming) {
  std::vector<cv::DMatch> good;
  if (query.rows < 1 || train.rows < 2) return good;
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.clear();
  matcher.add(std::vector<cv::Mat>{train});
  matcher.train();
  matcher.knnMatch(query, knn, 2);
  std::vector<int> owner(static_cast<size_t>(train.rows), -1);
  for (const auto& list : knn) {
    if (list.size() < 2) continue;
    const cv::DMatch& best = list[0];
    if (best.distance > max_hamming || best.distance > ratio * list[1].distance) continue;
    int& slot = owner[static_cast<size_t>(best.trainIdx)];
    if (slot < 0) {
      slot = static_cast<int>(good.size());
      good.push_back(best);
    } else if (good[static_cast<size_t>(slot)].distance > best.distance) {
      good[static_cast<size_t>(slot)] = best;
    }
  }
  return good;
}

}  // namespace covis::slam
