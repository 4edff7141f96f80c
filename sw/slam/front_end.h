#pragma once

#include <functional>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>

#include "sw/accel/accel_options.h"
#include "sw/accel/accelerator.h"
#include "sw/core/accel_stats.h"

namespace covis::slam {

struct FrontEndOptions {
  // About what Endres et al. extract with ORB on the TUM Kinect sequences (1117 +- 558 per frame).
  int features = 1000;
  int fast_threshold = 20;  // cv::ORB's default, as covis::Orb
  int levels = 8;
  accel::AccelOptions accel;  // where ORB and the matcher run (--accel)
  void Check() const;
};

// The feature detector and the descriptor matcher of a run. Everything past their creation uses only the OpenCV
// interfaces (detectAndCompute, add/train/knnMatch).
struct FrontEnd {
  cv::Ptr<cv::Feature2D> detector;
  cv::Ptr<cv::DescriptorMatcher> matcher;
  std::string detector_name, matcher_name;
  // What the last detectAndCompute / knnMatch cost and where it ran.
  std::function<AccelRunStats()> detector_run, matcher_run;
  // The one accelerator both kernels share; its record of the calls says what ran.
  std::shared_ptr<accel::Accelerator> accelerator;
};

// covis::Orb and covis::match::Matcher on the backend options.accel names. Throws InputError for bad options.
FrontEnd CreateFrontEnd(const FrontEndOptions& options);

// Ratio-tested matches of `query` rows against `train` rows (2-NN through `matcher`, train set uploaded once),
// each train row used by at most one query (the closest).
std::vector<cv::DMatch> MatchDescriptors(cv::DescriptorMatcher& matcher, const cv::Mat& query, const cv::Mat& train,
                                         double ratio, int max_hamming);

}  // namespace covis::slam
