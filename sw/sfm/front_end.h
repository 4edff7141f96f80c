#pragma once

#include <string>
#include <vector>

#include <opencv2/features2d.hpp>

namespace covis::sfm {

// Which implementation runs the front end. Only the host CPU exists today; the accelerated backends (ORB and
// matcher accelerators in the Verilator twin or on the board) plug in here when their drivers exist.
enum class FrontEndBackend { kCpu };

struct FrontEndOptions {
  FrontEndBackend backend = FrontEndBackend::kCpu;
  int num_features = 2000;      // the figure the anchors measured cv::ORB with on KITTI
  float scale_factor = 1.2f;    // cv::ORB defaults: 8 levels, 1.2, FAST threshold 20, 31 px patch
  int levels = 8;
  int fast_threshold = 20;
  double ratio = 0.8;           // Lowe's ratio; ambiguous matches along repeated texture are dropped
  int max_hamming = 64;         // a quarter of the 256 bits: beyond it two ORB descriptors are unrelated
  void Check() const;
};

// The only place where the feature detector and the descriptor matcher are chosen, so that swapping cv::ORB /
// cv::BFMatcher for covis::Orb / covis::Matcher (or an accelerated backend) is an edit of front_end.cc.
struct FrontEnd {
  cv::Ptr<cv::Feature2D> detector;
  cv::Ptr<cv::DescriptorMatcher> matcher;
  std::string detector_name, matcher_name;
};
FrontEnd CreateFrontEnd(const FrontEndOptions& options);

// Parses --accel: "none"/"cpu" -> kCpu; the accelerator names are refused with a message saying that the
// accelerator does not exist yet (never a silent software fallback reported as accelerated).
FrontEndBackend ParseBackend(const std::string& name);

// k=2 matching of query rows against train rows restricted to `mask` (query x train CV_8U, empty = all), then
// the ratio and Hamming tests. `knn_seconds` / `select_seconds` receive the host time of the two parts.
std::vector<cv::DMatch> RatioMatch(cv::DescriptorMatcher& matcher, const cv::Mat& query, const cv::Mat& train,
                                   const cv::Mat& mask, double ratio, int max_hamming, double* knn_seconds,
                                   double* select_seconds);

}  // namespace covis::sfm
