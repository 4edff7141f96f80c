#pragma once
// A descriptor matcher whose every k-NN result from covis::Matcher on the matcher accelerator (twin or board) is
// compared with the exact software engine (bf, the golden model) before it is returned: train index, image index
// and distance of every neighbour, in order. A difference throws CosimMismatch; a search that did not run on the
// requested hardware is refused too. Unmasked knnMatch only (as covis::Matcher).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>

#include "sw/accel/accelerator.h"
#include "sw/core/accel_stats.h"
#include "sw/match/matcher.h"
#include "sw/pipeline/cosim_check.h"

namespace covis::pipeline {

// The first difference between two k-NN lists ("" when equal), e.g. "query 17, neighbour 1: train 40 distance 31
// vs golden train 41 distance 31".
std::string CompareKnn(const std::vector<std::vector<cv::DMatch>>& hardware,
                       const std::vector<std::vector<cv::DMatch>>& golden);

class CosimMatcher : public cv::DescriptorMatcher {
 public:
  // Makes the Matcher whose results are checked (each clone asks for its own).
  using HardwareMatcher = std::function<cv::Ptr<match::Matcher>()>;

  // options.accel.backend: sim or board (InputError otherwise). The hardware side runs on `accelerator` (shared
  // with the pipeline's other kernels and with clones; one made from options.accel when empty); the golden side
  // uses the same options in software with bf.
  explicit CosimMatcher(const match::MatcherOptions& options, std::shared_ptr<accel::Accelerator> accelerator = {});
  // The hardware side from `hardware` instead, which must report runs on options.accel.backend (tests).
  CosimMatcher(const match::MatcherOptions& options, HardwareMatcher hardware);

  bool isMaskSupported() const override { return false; }
  void add(cv::InputArrayOfArrays descriptors) override;
  void clear() override;
  void train() override;
  cv::Ptr<cv::DescriptorMatcher> clone(bool emptyTrainData = false) const override;

  const AccelRunStats& last_run() const { return hardware_->last_run(); }
  const CosimTotals& totals() const { return totals_; }
  std::string hardware() const;

 protected:
  void knnMatchImpl(cv::InputArray queryDescriptors, std::vector<std::vector<cv::DMatch>>& matches, int k,
                    cv::InputArrayOfArrays masks, bool compactResult) override;
  void radiusMatchImpl(cv::InputArray queryDescriptors, std::vector<std::vector<cv::DMatch>>& matches,
                       float maxDistance, cv::InputArrayOfArrays masks, bool compactResult) override;

 private:
  match::MatcherOptions options_;
  HardwareMatcher make_hardware_;
  cv::Ptr<match::Matcher> hardware_, golden_;
  CosimTotals totals_;
};

}  // namespace covis::pipeline
