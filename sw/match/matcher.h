#pragma once

// covis::Matcher: a cv::DescriptorMatcher whose search runs on the fabric (board), on its Verilator twin (sim),
// on the exact SIMD software engine (bf), or through FLANN (approximate: LSH for binary, randomized kd-trees for
// float descriptors). Drop-in for cv::BFMatcher in code that uses add/train/match/knnMatch without masks.

#include <memory>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>

#include "sw/accel/accel_options.h"
#include "sw/core/accel_stats.h"
#include "sw/match/bf_engine.h"
#include "sw/match/knn_engine.h"
#include "sw/match/knn_types.h"
#include "sw/match/quantize.h"

namespace covis::match {

// The software search: bf = exact SIMD brute force, equal to the fabric bit for bit; flann = approximate.
enum class SoftwareSearch { kBf, kFlann };

const char* SoftwareSearchName(SoftwareSearch search);     // "bf", "flann"
SoftwareSearch ParseSoftwareSearch(const std::string& name);  // throws covis::InputError listing the choices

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
  // Where the exact search runs (sw/accel/accel_options.h): auto = the board's matcher when present, board, sim =
  // its twin; the exact software engine (bf) answers whenever the fabric does not. off = `search` in software.
  accel::AccelOptions accel;
  // The software search: with accel off, and under auto when the board has no matcher. Once the fabric has
  // answered (board, sim, auto with the board) the software behind it is exact (bf) whatever this says: after a
  // fault a FLANN answer could not equal the fabric's.
  SoftwareSearch search = SoftwareSearch::kBf;
  // cv::NORM_HAMMING for CV_8U binary descriptors; cv::NORM_L2SQR or cv::NORM_L2 for CV_32F descriptors (quantised
  // per `quantize` for the exact engines) or CV_8U vectors (searched as they are).
  int norm = cv::NORM_HAMMING;
  int max_k = kMaxK;  // knnMatch refuses k above this (1..kMaxK)
  QuantizeOptions quantize;
  FlannOptions flann;
  BfEngineOptions bf;

  void Check() const;  // throws covis::InputError naming the bad field
  // FLANN searches for certain (accel off, search flann): no exact engine, no integer distances. Under auto with
  // search flann the Matcher decides when it is made (FLANN when no matcher is on the board).
  bool RunsFlann() const { return accel.backend == accel::Backend::kOff && search == SoftwareSearch::kFlann; }
};

// How logs and reports name the choice: "auto", "board", "sim", or with accel off "bf" / "flann".
std::string BackendName(const MatcherOptions& options);

class Matcher : public cv::DescriptorMatcher {
 public:
  // The engine (KnnEngine::Create) is made here and serves every train() and search of this Matcher. With an
  // accelerator, on `accelerator` (shared with the pipeline's other kernels and with clones of this Matcher), or
  // on one made from options.accel when it is empty. InputError for invalid options.
  explicit Matcher(const MatcherOptions& options = {}, std::shared_ptr<accel::Accelerator> accelerator = {});
  // On an engine of the caller's (options.RunsFlann() must be false). clone() makes its copy's engine from the
  // options.
  Matcher(const MatcherOptions& options, std::unique_ptr<KnnEngine> engine);
  static cv::Ptr<Matcher> Create(const MatcherOptions& options = {},
                                 std::shared_ptr<accel::Accelerator> accelerator = {});
  static cv::Ptr<Matcher> Create(const MatcherOptions& options, std::unique_ptr<KnnEngine> engine);

  bool isMaskSupported() const override { return false; }
  void add(cv::InputArrayOfArrays descriptors) override;
  void clear() override;
  void train() override;
  cv::Ptr<cv::DescriptorMatcher> clone(bool emptyTrainData = false) const override;

  // The exact integer k-NN against the trained set (Hamming, or squared L2 on quantised values), for callers that
  // need the raw distances. Not available with FLANN (throws covis::InputError).
  KnnResult KnnSearch(const cv::Mat& query, int k);

  // Backend actually searching after train() and after each search: "board", "sim", "bf" (also once the
  // accelerator fell back) or "flann".
  // Whether the searches are FLANN's (options().RunsFlann(), or auto with search flann and no matcher on a board).
  bool runs_flann() const { return runs_flann_; }
  std::string ActiveBackend() const { return active_; }
  // What the last knnMatch / match / KnnSearch cost (backend, fabric cycles of the twin, clock). After a flann or
  // bf search, or before any search, backend is "software" and no cycles are counted.
  const AccelRunStats& last_run() const { return last_run_; }
  const MatcherOptions& options() const { return options_; }
  // The accelerator the engine runs on (empty in software).
  const std::shared_ptr<accel::Accelerator>& accelerator() const { return accelerator_; }

 protected:
  void knnMatchImpl(cv::InputArray queryDescriptors, std::vector<std::vector<cv::DMatch>>& matches, int k,
                    cv::InputArrayOfArrays masks, bool compactResult) override;
  void radiusMatchImpl(cv::InputArray queryDescriptors, std::vector<std::vector<cv::DMatch>>& matches,
                       float maxDistance, cv::InputArrayOfArrays masks, bool compactResult) override;

 private:
  cv::Mat ToEngineDescriptors(const cv::Mat& descriptors, const char* what) const;
  void Invalidate();
  // Converts a global train row into (imgIdx, trainIdx) of the add()ed collection.
  void Localise(cv::DMatch& m) const;

  MatcherOptions options_;
  std::shared_ptr<accel::Accelerator> accelerator_;
  bool runs_flann_ = false;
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
