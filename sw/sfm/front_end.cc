#include "sw/sfm/front_end.h"

#include <chrono>

#include "sw/sfm/cpu_clock.h"

#include "sw/core/error.h"

namespace covis::sfm {

void FrontEndOptions::Check() const {
  if (num_features < 50 || num_features > 100000) throw InputError("front end: num_features must be in [50, 100000]");
  if (!(scale_factor > 1.0f && scale_factor < 2.0f)) throw InputError("front end: scale_factor must be in (1, 2)");
  if (levels < 1 || levels > 16) throw InputError("front end: levels must be in [1, 16]");
  if (fast_threshold < 1 || fast_threshold > 254) throw InputError("front end: fast_threshold must be in [1, 254]");
  if (!(ratio > 0 && ratio <= 1)) throw InputError("front end: ratio must be in (0, 1]");
  if (max_hamming < 1 || max_hamming > 256) throw InputError("front end: max_hamming must be in [1, 256]");
}

FrontEndBackend ParseBackend(const std::string& name) {
  if (name == "none" || name == "cpu") return FrontEndBackend::kCpu;
  if (name == "twin" || name == "sim" || name == "board" || name == "orb" || name == "match") {
    throw InputError("--accel " + name + ": the ORB and matcher accelerators are not available in this build yet "
                     "(no accelerator); use --accel none");
  }
  throw InputError("--accel must be none (accelerated backends: not available yet), got '" + name + "'");
}

FrontEnd CreateFrontEnd(const FrontEndOptions& options) {
  options.Check();
  FrontEnd fe;
  switch (options.backend) {
    case FrontEndBackend::kCpu:
      fe.detector = cv::ORB::create(options.num_features, options.scale_factor, options.levels, 31, 0, 2,
                                    cv::ORB::HARRIS_SCORE, 31, options.fast_threshold);
      fe.matcher = cv::BFMatcher::create(cv::NORM_HAMMING, false);
      fe.detector_name = "cv::ORB";
      fe.matcher_name = "cv::BFMatcher(Hamming)";
      break;
  }
  return fe;
}

std::vector<cv::DMatch> RatioMatch(cv::DescriptorMatcher& matcher, const cv::Mat& query, const cv::Mat& train,
                                   const cv::Mat& mask, double ratio, int max_hamming, double* knn_seconds,
                                   double* select_seconds) {
  std::vector<cv::DMatch> good;
  if (query.empty() || train.empty()) return good;
  auto t0 = ProcessCpuClock::now();
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(query, train, knn, 2, mask, true);
  auto t1 = ProcessCpuClock::now();
  // Each train descriptor may answer one query only: keep the closest claimant.
  std::vector<int> owner(train.rows, -1);
  for (const auto& m : knn) {
    if (m.empty() || m[0].distance > max_hamming) continue;
    if (m.size() > 1 && m[0].distance > ratio * m[1].distance) continue;
    const int t = m[0].trainIdx;
    if (owner[t] < 0 || good[owner[t]].distance > m[0].distance) {
      if (owner[t] < 0) {
        owner[t] = static_cast<int>(good.size());
        good.push_back(m[0]);
      } else {
        good[owner[t]] = m[0];
      }
    }
  }
  auto t2 = ProcessCpuClock::now();
  if (knn_seconds) *knn_seconds += std::chrono::duration<double>(t1 - t0).count();
  if (select_seconds) *select_seconds += std::chrono::duration<double>(t2 - t1).count();
  return good;
}

}  // namespace covis::sfm
