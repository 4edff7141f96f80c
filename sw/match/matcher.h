#pragma once

// covis::Matcher: a cv::DescriptorMatcher whose search runs on the fabric (board), on its Verilator twin (sim),
// on the exact SIMD software engine (bf), or through FLANN (approximate: LSH for binary, randomized kd-trees for
// float descriptors). Drop-in for cv::BFMatcher in code that uses add/train/match/knnMatch without masks.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>

#include "sw/core/accel_stats.h"
#include "sw/match/bf_engine.h"
#include "sw/match/knn_engine.h"
#include "sw/match/knn_types.h"
#include "sw/match/quantize.h"

namespace covis::match {

// auto: the board when its engine is registered, reachable and supports the request, otherwise bf (never sim:
// the twin is a verification tool, orders of magnitude slower than software).
enum class MatcherBackend { kAuto, kBoard, kSim, kBf, kFlann };

std::string BackendName(MatcherBackend backend);
MatcherBackend ParseBackend(const std::string& name);  // throws covis::InputError listing the choices

struct FlannOptions {
  // LSH (binary descriptors); OpenCV's defaults are 12 / 20 / 2.
  int lsh_table_number = 12;
  int lsh_key_size = 20;
  int lsh_multi_probe_level = 2;
  // Randomized kd-trees (float descriptors).
  int kdtree_trees = 4;
  // Leaves visited per query (FLANN SearchParams checks); -1 = unlimited (exact for kd-trees, slow).
  int checks = 32;

  void Check() const;
};

struct MatcherOptions {
  MatcherBackend backend = MatcherBackend::kAuto;
  // cv::NORM_HAMMING for CV_8U binary descriptors; cv::NORM_L2SQR or cv::NORM_L2 for CV_32F descriptors (quantised
  // per `quantize` for the exact engines) or CV_8U vectors (searched as they are).
  int norm = cv::NORM_HAMMING;
  int max_k = kMaxK;  // knnMatch refuses k above this (1..kMaxK)
  QuantizeOptions quantize;
  FlannOptions flann;
  BfEngineOptions bf;

  void Check() const;  // throws covis::InputError naming the bad field
};

class Matcher : public cv::DescriptorMatcher {
 public:
  explicit Matcher(const MatcherOptions& options = {});
  static cv::Ptr<Matcher> Create(const MatcherOptions& options = {});

  bool isMaskSupported() const override { return false; }
  void add(cv::InputArrayOfArrays descriptors) override;
  void clear() override;
  void train() override;
  cv::Ptr<cv::DescriptorMatcher> clone(bool emptyTrainData = false) const override;

  // The exact integer k-NN against the trained set (Hamming, or squared L2 on quantised values), for callers that
  // need the raw distances. Not available with the flann backend (throws covis::InputError).
  KnnResult KnnSearch(const cv::Mat& query, int k);

  // Backend actually searching after train(): "board", "sim", "bf" or "flann" (auto resolved).
  std::string ActiveBackend() const { return active_; }
  // What the last knnMatch / match / KnnSearch cost (backend, fabric cycles of the twin, clock). After a flann or
  // bf search, or before any search, backend is "software" and no cycles are counted.
  const AccelRunStats& last_run() const { return last_run_; }
  const MatcherOptions& options() const { return options_; }

 protected:
  void knnMatchImpl(cv::InputArray queryDescriptors, std::vector<std::vector<cv::DMatch>>& matches, int k,
                    cv::InputArrayOfArrays masks, bool compactResult) override;
  void radiusMatchImpl(cv::InputArray queryDescriptors, std::vector<std::vector<cv::DMatch>>& matches,
                       float maxDistance, cv::InputArrayOfArrays masks, bool compactResult) override;

 private:
  cv::Mat ToEngineDescriptors(const cv::Mat& descriptors, const char* what) const;
  void Invalidate();
  void SelectEngine(Metric metric, int dims);
  // Converts a global train row into (imgIdx, trainIdx) of the add()ed collection.
  void Localise(cv::DMatch& m) const;

  MatcherOptions options_;
  bool trained_ = false;
  int train_type_ = -1;
  int train_cols_ = 0;
  std::vector<int> image_offsets_;  // first global row of every added image
  std::unique_ptr<KnnEngine> engine_;
  cv::Ptr<cv::FlannBasedMatcher> flann_;
  std::string active_;
  AccelRunStats last_run_;
};

}  // namespace covis::match
