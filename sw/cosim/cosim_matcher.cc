#include "sw/cosim/cosim_matcher.h"

#include <sstream>

#include "sw/core/error.h"

namespace covis::pipeline {

std::string CompareKnn(const std::vector<std::vector<cv::DMatch>>& hardware,
                       const std::vector<std::vector<cv::DMatch>>& golden) {
  if (hardware.size() != golden.size()) {
    return std::to_string(hardware.size()) + " query rows, golden " + std::to_string(golden.size());
  }
  for (size_t q = 0; q < golden.size(); ++q) {
    if (hardware[q].size() != golden[q].size()) {
      return "query " + std::to_string(q) + ": " + std::to_string(hardware[q].size()) + " neighbours, golden " +
             std::to_string(golden[q].size());
    }
    for (size_t n = 0; n < golden[q].size(); ++n) {
      const cv::DMatch& h = hardware[q][n];
      const cv::DMatch& g = golden[q][n];
      // Distances are integers (Hamming / squared L2 of u8 values) carried in float: equal means equal.
      if (h.queryIdx != g.queryIdx || h.trainIdx != g.trainIdx || h.imgIdx != g.imgIdx || h.distance != g.distance) {
        std::ostringstream o;
        o << "query " << q << ", neighbour " << n << ": train " << h.trainIdx << " (image " << h.imgIdx << ") distance "
          << h.distance << " vs golden train " << g.trainIdx << " (image " << g.imgIdx << ") distance " << g.distance;
        return o.str();
      }
    }
  }
  return "";
}

namespace {

const match::MatcherOptions& HardwareOptions(const match::MatcherOptions& options) {
  if (options.accel.backend != accel::Backend::kSim && options.accel.backend != accel::Backend::kBoard) {
    throw InputError("cosim matcher: backend " + match::BackendName(options) +
                     " is not hardware; use sim (the twin) or board");
  }
  options.Check();
  return options;
}

CosimMatcher::HardwareMatcher OnAccelerator(const match::MatcherOptions& options,
                                            std::shared_ptr<accel::Accelerator> accelerator) {
  if (!accelerator) accelerator = accel::Accelerator::Create(HardwareOptions(options).accel);
  return [options, accelerator] { return match::Matcher::Create(options, accelerator); };
}

}  // namespace

CosimMatcher::CosimMatcher(const match::MatcherOptions& options, std::shared_ptr<accel::Accelerator> accelerator)
    : CosimMatcher(options, OnAccelerator(options, std::move(accelerator))) {}

CosimMatcher::CosimMatcher(const match::MatcherOptions& options, HardwareMatcher hardware)
    : options_(HardwareOptions(options)), make_hardware_(std::move(hardware)) {
  hardware_ = make_hardware_();
  match::MatcherOptions golden = options_;
  golden.accel.backend = accel::Backend::kOff;
  golden.search = match::SoftwareSearch::kBf;
  golden_ = match::Matcher::Create(golden);
}

std::string CosimMatcher::hardware() const { return "matcher accelerator (" + match::BackendName(options_) + ")"; }

void CosimMatcher::add(cv::InputArrayOfArrays descriptors) {
  cv::DescriptorMatcher::add(descriptors);  // keeps empty() and getTrainDescriptors() meaningful
  hardware_->add(descriptors);
  golden_->add(descriptors);
}

void CosimMatcher::clear() {
  cv::DescriptorMatcher::clear();
  hardware_->clear();
  golden_->clear();
}

void CosimMatcher::train() {
  hardware_->train();
  golden_->train();
}

cv::Ptr<cv::DescriptorMatcher> CosimMatcher::clone(bool emptyTrainData) const {
  auto copy = cv::makePtr<CosimMatcher>(options_, make_hardware_);
  if (!emptyTrainData) {
    for (const cv::Mat& m : trainDescCollection) copy->add(std::vector<cv::Mat>{m.clone()});
  }
  return copy;
}

void CosimMatcher::knnMatchImpl(cv::InputArray queryDescriptors, std::vector<std::vector<cv::DMatch>>& matches, int k,
                                cv::InputArrayOfArrays masks, bool compactResult) {
  std::vector<std::vector<cv::DMatch>> golden;
  hardware_->knnMatch(queryDescriptors, matches, k, masks, compactResult);
  const AccelRunStats& run = hardware_->last_run();
  const std::string want = match::BackendName(options_);
  if (run.backend != want) {
    throw CosimMismatch("cosim matcher: the search ran on '" + run.backend + "', not " + want);
  }
  golden_->knnMatch(queryDescriptors, golden, k, masks, compactResult);
  const std::string diff = CompareKnn(matches, golden);
  if (!diff.empty()) {
    throw CosimMismatch("cosim matcher: the " + want + " k-NN (k = " + std::to_string(k) +
                        ") differs from the exact software search: " + diff);
  }
  ++totals_.calls;
  for (const auto& row : golden) totals_.items += row.size();
  totals_.fabric_cycles += run.fabric_cycles;
  if (run.clock_hz > 0) totals_.clock_hz = run.clock_hz;
}

void CosimMatcher::radiusMatchImpl(cv::InputArray, std::vector<std::vector<cv::DMatch>>&, float, cv::InputArrayOfArrays,
                                   bool) {
  throw InputError("cosim matcher: radiusMatch is not checked; use knnMatch");
}

}  // namespace covis::pipeline
