#include "sw/match/knn_filters.h"

#include <cmath>
#include <string>

#include "sw/core/error.h"

namespace covis::match {

Ratio Ratio::FromDouble(double r) {
  if (!std::isfinite(r) || r <= 0.0 || r > 1.0) {
    throw InputError("ratio test: the ratio must be in (0, 1], got " + std::to_string(r));
  }
  Ratio out;
  out.den = 65536;
  out.num = static_cast<uint32_t>(std::lround(r * 65536.0));
  if (out.num == 0) out.num = 1;
  return out;
}

std::vector<cv::DMatch> RatioTest(const KnnResult& knn, Ratio ratio) {
  if (knn.k < 2) throw InputError("ratio test needs k >= 2 neighbours per query, got k = " + std::to_string(knn.k));
  if (ratio.den == 0 || ratio.num == 0 || ratio.num > ratio.den) {
    throw InputError("ratio test: ratio " + std::to_string(ratio.num) + "/" + std::to_string(ratio.den) +
                     " is not in (0, 1]");
  }
  std::vector<cv::DMatch> kept;
  for (int q = 0; q < knn.queries; ++q) {
    const KnnEntry& a = knn.At(q, 0);
    const KnnEntry& b = knn.At(q, 1);
    if (a.train == kNoNeighbour || b.train == kNoNeighbour) continue;
    if (static_cast<uint64_t>(a.distance) * ratio.den < static_cast<uint64_t>(ratio.num) * b.distance) {
      kept.emplace_back(q, a.train, 0, static_cast<float>(a.distance));
    }
  }
  return kept;
}

std::vector<cv::DMatch> RatioTest(const std::vector<std::vector<cv::DMatch>>& knn, float ratio) {
  if (!std::isfinite(ratio) || ratio <= 0.0f || ratio > 1.0f) {
    throw InputError("ratio test: the ratio must be in (0, 1], got " + std::to_string(ratio));
  }
  std::vector<cv::DMatch> kept;
  for (const auto& list : knn) {
    if (list.size() >= 2 && list[0].distance < ratio * list[1].distance) kept.push_back(list[0]);
  }
  return kept;
}

std::vector<cv::DMatch> CrossCheck(const KnnResult& forward, const KnnResult& backward) {
  std::vector<cv::DMatch> kept;
  for (int q = 0; q < forward.queries; ++q) {
    const KnnEntry& f = forward.At(q, 0);
    if (f.train == kNoNeighbour) continue;
    if (f.train >= backward.queries) {
      throw InputError("cross-check: forward result refers to train row " + std::to_string(f.train) +
                       " but the backward search has only " + std::to_string(backward.queries) + " rows");
    }
    if (backward.At(f.train, 0).train == q) kept.emplace_back(q, f.train, 0, static_cast<float>(f.distance));
  }
  return kept;
}

std::vector<cv::DMatch> CrossCheck(const std::vector<std::vector<cv::DMatch>>& forward,
                                   const std::vector<std::vector<cv::DMatch>>& backward) {
  std::vector<cv::DMatch> kept;
  for (const auto& list : forward) {
    if (list.empty()) continue;
    const cv::DMatch& f = list[0];
    if (f.trainIdx < 0 || f.trainIdx >= static_cast<int>(backward.size())) {
      throw InputError("cross-check: forward match refers to train row " + std::to_string(f.trainIdx) +
                       " but the backward search has only " + std::to_string(backward.size()) + " rows");
    }
    const auto& back = backward[f.trainIdx];
    if (!back.empty() && back[0].trainIdx == f.queryIdx) kept.push_back(f);
  }
  return kept;
}

}  // namespace covis::match
