#include "sw/match/matcher.h"

#include <algorithm>
#include <cmath>

#include "sw/accel/accelerator.h"
#include "sw/core/error.h"
#include "sw/match/knn_golden.h"
#include "sw/match/match_accel_engine.h"

namespace covis::match {

const char* SoftwareSearchName(SoftwareSearch search) {
  return search == SoftwareSearch::kFlann ? "flann" : "bf";
}

SoftwareSearch ParseSoftwareSearch(const std::string& name) {
  if (name == "bf") return SoftwareSearch::kBf;
  if (name == "flann") return SoftwareSearch::kFlann;
  throw InputError("unknown software search '" + name + "' (choose bf or flann)");
}

std::string BackendName(const MatcherOptions& options) {
  if (options.accel.backend == accel::Backend::kOff) return SoftwareSearchName(options.search);
  return accel::BackendName(options.accel.backend);
}

void FlannOptions::Check() const {
  if (lsh_table_number < 1 || lsh_table_number > 64) {
    throw InputError("FlannOptions.lsh_table_number must be in 1..64, got " + std::to_string(lsh_table_number));
  }
  if (lsh_key_size < 1 || lsh_key_size > 32) {
    throw InputError("FlannOptions.lsh_key_size must be in 1..32, got " + std::to_string(lsh_key_size));
  }
  if (lsh_multi_probe_level < 0 || lsh_multi_probe_level > 4) {
    throw InputError("FlannOptions.lsh_multi_probe_level must be in 0..4, got " + std::to_string(lsh_multi_probe_level));
  }
  if (kdtree_trees < 1 || kdtree_trees > 64) {
    throw InputError("FlannOptions.kdtree_trees must be in 1..64, got " + std::to_string(kdtree_trees));
  }
  if (checks != -1 && checks < 1) {
    throw InputError("FlannOptions.checks must be -1 (unlimited) or >= 1, got " + std::to_string(checks));
  }
}

void MatcherOptions::Check() const {
  if (norm != cv::NORM_HAMMING && norm != cv::NORM_L2 && norm != cv::NORM_L2SQR) {
    throw InputError("MatcherOptions.norm must be NORM_HAMMING, NORM_L2 or NORM_L2SQR, got " + std::to_string(norm));
  }
  if (max_k < 1 || max_k > kMaxK) {
    throw InputError("MatcherOptions.max_k must be in 1.." + std::to_string(kMaxK) + ", got " + std::to_string(max_k));
  }
  accel.Check();
  quantize.Check();
  flann.Check();
  bf.Check();
}

Matcher::Matcher(const MatcherOptions& options, std::shared_ptr<accel::Accelerator> accelerator)
    : options_(options), accelerator_(std::move(accelerator)) {
  options_.Check();
  runs_flann_ = options_.RunsFlann();
  if (runs_flann_) return;
  if (options_.accel.backend == accel::Backend::kOff) {
    accelerator_.reset();
  } else if (!accelerator_) {
    accelerator_ = accel::Accelerator::Create(options_.accel);
  }
  if (options_.search == SoftwareSearch::kFlann && options_.accel.backend == accel::Backend::kAuto) {
    std::string why;
    if (!accelerator_->PlatformFor(MatcherSite(), &why)) {
      runs_flann_ = true;  // no matcher on a board: the software search asked for answers
      accelerator_.reset();
      return;
    }
  }
  engine_ = KnnEngine::Create(options_, accelerator_);
}

Matcher::Matcher(const MatcherOptions& options, std::unique_ptr<KnnEngine> engine)
    : options_(options), engine_(std::move(engine)) {
  options_.Check();
  if (!engine_) throw InputError("covis::Matcher: no engine given");
  if (options_.RunsFlann()) throw InputError("covis::Matcher: FLANN searches without an engine; set accel or search bf");
}

cv::Ptr<Matcher> Matcher::Create(const MatcherOptions& options, std::shared_ptr<accel::Accelerator> accelerator) {
  return cv::makePtr<Matcher>(options, std::move(accelerator));
}

cv::Ptr<Matcher> Matcher::Create(const MatcherOptions& options, std::unique_ptr<KnnEngine> engine) {
  return cv::Ptr<Matcher>(new Matcher(options, std::move(engine)));
}

void Matcher::Invalidate() {
  trained_ = false;
  flann_.release();
  active_.clear();
}

void Matcher::add(cv::InputArrayOfArrays descriptors) {
  cv::DescriptorMatcher::add(descriptors);
  Invalidate();
}

void Matcher::clear() {
  cv::DescriptorMatcher::clear();
  Invalidate();
}

cv::Ptr<cv::DescriptorMatcher> Matcher::clone(bool emptyTrainData) const {
  auto copy = cv::makePtr<Matcher>(options_, accelerator_);
  if (!emptyTrainData) {
    for (const cv::Mat& m : trainDescCollection) copy->trainDescCollection.push_back(m.clone());
  }
  return copy;
}

cv::Mat Matcher::ToEngineDescriptors(const cv::Mat& descriptors, const char* what) const {
  if (options_.norm == cv::NORM_HAMMING) {
    if (descriptors.type() != CV_8UC1) {
      throw InputError(std::string(what) + ": NORM_HAMMING needs CV_8UC1 binary descriptors, got " +
                       cv::typeToString(descriptors.type()));
    }
    return descriptors;
  }
  if (descriptors.type() == CV_8UC1) return descriptors;
  if (descriptors.type() == CV_32FC1) return QuantizeU8(descriptors, options_.quantize);
  throw InputError(std::string(what) + ": L2 matching needs CV_32FC1 or CV_8UC1 descriptors, got " +
                   cv::typeToString(descriptors.type()));
}

void Matcher::train() {
  if (trained_) return;
  image_offsets_.clear();
  if (!utrainDescCollection.empty() && trainDescCollection.empty()) {
    for (const cv::UMat& u : utrainDescCollection) trainDescCollection.push_back(u.getMat(cv::ACCESS_READ).clone());
    utrainDescCollection.clear();
  }
  std::vector<cv::Mat> parts;
  train_type_ = -1;
  train_cols_ = 0;
  int rows = 0;
  for (size_t i = 0; i < trainDescCollection.size(); ++i) {
    const cv::Mat& m = trainDescCollection[i];
    image_offsets_.push_back(rows);
    if (m.empty()) continue;
    if (train_type_ == -1) {
      train_type_ = m.type();
      train_cols_ = m.cols;
    } else if (m.type() != train_type_ || m.cols != train_cols_) {
      throw InputError("matcher: train image " + std::to_string(i) + " has descriptors of type " +
                       cv::typeToString(m.type()) + " x " + std::to_string(m.cols) + ", earlier ones " +
                       cv::typeToString(train_type_) + " x " + std::to_string(train_cols_));
    }
    parts.push_back(m);
    rows += m.rows;
  }
  cv::Mat all;
  if (!parts.empty()) cv::vconcat(parts, all);
  if (runs_flann_) {
    if (!all.empty()) {
      cv::Ptr<cv::flann::IndexParams> index;
      if (options_.norm == cv::NORM_HAMMING) {
        ToEngineDescriptors(all, "train descriptors");  // type check
        index = cv::makePtr<cv::flann::LshIndexParams>(options_.flann.lsh_table_number, options_.flann.lsh_key_size,
                                                       options_.flann.lsh_multi_probe_level);
      } else {
        if (all.type() != CV_32FC1) {
          throw InputError("matcher search 'flann' with an L2 norm needs CV_32FC1 descriptors, got " +
                           cv::typeToString(all.type()));
        }
        index = cv::makePtr<cv::flann::KDTreeIndexParams>(options_.flann.kdtree_trees);
      }
      flann_ = cv::makePtr<cv::FlannBasedMatcher>(index, cv::makePtr<cv::flann::SearchParams>(options_.flann.checks));
      flann_->add(std::vector<cv::Mat>{all});
      flann_->train();
    }
    active_ = "flann";
    trained_ = true;
    return;
  }
  cv::Mat engine_train = all.empty() ? all : ToEngineDescriptors(all, "train descriptors");
  const Metric metric = options_.norm == cv::NORM_HAMMING ? Metric::kHamming : Metric::kSquaredL2U8;
  engine_->SetTrain(metric, ViewOf(engine_train, "train descriptors"));
  active_ = engine_->Name();
  trained_ = true;
}

KnnResult Matcher::KnnSearch(const cv::Mat& query, int k) {
  if (runs_flann_) {
    throw InputError("Matcher::KnnSearch: FLANN has no exact integer k-NN; use knnMatch");
  }
  if (k < 1 || k > options_.max_k) {
    throw InputError("matcher: k must be in 1.." + std::to_string(options_.max_k) + ", got " + std::to_string(k));
  }
  train();
  if (!query.empty() && train_type_ != -1 && (query.type() != train_type_ || query.cols != train_cols_)) {
    throw InputError("matcher: query descriptors are " + cv::typeToString(query.type()) + " x " +
                     std::to_string(query.cols) + " but train descriptors " + cv::typeToString(train_type_) + " x " +
                     std::to_string(train_cols_));
  }
  cv::Mat q = query.empty() ? cv::Mat() : ToEngineDescriptors(query, "query descriptors");
  DescriptorView view = ViewOf(q, "query descriptors");
  last_run_ = AccelRunStats{};
  KnnResult result = engine_->Search(view, k);
  last_run_ = engine_->LastRunStats();
  active_ = engine_->Name();
  return result;
}

void Matcher::Localise(cv::DMatch& m) const {
  auto it = std::upper_bound(image_offsets_.begin(), image_offsets_.end(), m.trainIdx);
  const int img = static_cast<int>(it - image_offsets_.begin()) - 1;
  m.imgIdx = img;
  m.trainIdx -= image_offsets_[img];
}

void Matcher::knnMatchImpl(cv::InputArray queryDescriptors, std::vector<std::vector<cv::DMatch>>& matches, int k,
                           cv::InputArrayOfArrays masks, bool /*compactResult*/) {
  if (!masks.empty()) {
    for (size_t i = 0; i < masks.total(); ++i) {
      if (!masks.getMat(static_cast<int>(i)).empty()) {
        throw InputError("covis::Matcher does not support match masks (filter the matches afterwards)");
      }
    }
  }
  const cv::Mat query = queryDescriptors.getMat();
  matches.clear();
  train();
  last_run_ = AccelRunStats{};
  if (runs_flann_) {
    if (k < 1 || k > options_.max_k) {
      throw InputError("matcher: k must be in 1.." + std::to_string(options_.max_k) + ", got " + std::to_string(k));
    }
    if (query.empty() || !flann_) return;
    if (query.type() != train_type_ || query.cols != train_cols_) {
      throw InputError("matcher: query descriptors are " + cv::typeToString(query.type()) + " x " +
                       std::to_string(query.cols) + " but train descriptors " + cv::typeToString(train_type_) +
                       " x " + std::to_string(train_cols_));
    }
    flann_->knnMatch(query, matches, k);
    const bool square = options_.norm == cv::NORM_L2SQR;  // FlannBasedMatcher reports L2, not its square
    for (auto& list : matches) {
      list.erase(std::remove_if(list.begin(), list.end(), [](const cv::DMatch& m) { return m.trainIdx < 0; }),
                 list.end());
      for (cv::DMatch& m : list) {
        if (square) m.distance *= m.distance;
        Localise(m);
      }
    }
    return;
  }
  KnnResult knn = KnnSearch(query, k);
  double scale = 1.0;
  if (options_.norm != cv::NORM_HAMMING && train_type_ == CV_32FC1) {
    scale = 1.0 / (options_.quantize.scale * options_.quantize.scale);
  }
  matches = ToDMatches(knn, scale, options_.norm == cv::NORM_L2);
  for (auto& list : matches) {
    for (cv::DMatch& m : list) Localise(m);
  }
}

void Matcher::radiusMatchImpl(cv::InputArray, std::vector<std::vector<cv::DMatch>>&, float, cv::InputArrayOfArrays,
                              bool) {
  throw InputError("covis::Matcher does not implement radiusMatch; use knnMatch and filter by distance");
}

}  // namespace covis::match
