#pragma once

// Filters over a k-NN result: Lowe's ratio test and mutual (cross-check) filtering. The KnnResult forms are
// integer-exact (what the fabric computes on its integer distances); the DMatch forms serve FLANN results.

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/match/knn_types.h"

namespace covis::match {

// A ratio r = num / den in (0, 1]. FromDouble rounds r to a multiple of 2^-16 (num / 65536), which is what the
// hardware's comparator takes; throws covis::InputError for r outside (0, 1] or non-finite.
struct Ratio {
  uint32_t num = 4;
  uint32_t den = 5;
  static Ratio FromDouble(double r);
};

// Keeps query q when it has at least two neighbours and d1 * den < num * d2 (64-bit, exact); returns the best
// match of every kept query, in query order (imgIdx 0, distance = raw integer distance). Needs k >= 2.
std::vector<cv::DMatch> RatioTest(const KnnResult& knn, Ratio ratio);

// Same on float distances (d1 < ratio * d2), for any matcher's knnMatch output with k >= 2.
std::vector<cv::DMatch> RatioTest(const std::vector<std::vector<cv::DMatch>>& knn, float ratio);

// Mutual nearest neighbours: keeps q -> t = forward.At(q, 0) when backward.At(t, 0).train == q, where forward is
// the query->train search and backward the train->query search (both any k >= 1, top-1 used). Equal to
// cv::BFMatcher(norm, crossCheck = true).match(query, train) including its tie rule. Throws covis::InputError
// when backward has fewer rows than forward refers to.
std::vector<cv::DMatch> CrossCheck(const KnnResult& forward, const KnnResult& backward);

// Same on DMatch lists (top-1 of each list used).
std::vector<cv::DMatch> CrossCheck(const std::vector<std::vector<cv::DMatch>>& forward,
                                   const std::vector<std::vector<cv::DMatch>>& backward);

}  // namespace covis::match
