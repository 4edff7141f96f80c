#pragma once

// The golden model of the matcher: an obviously-correct scalar exact k-NN that every other implementation (the
// SIMD bf engine, the HLS C-simulation, the RTL twin, the board) must equal bit for bit.

#include <vector>

#include <opencv2/core.hpp>

#include "sw/match/knn_types.h"

namespace covis::match {

// Distance between two descriptors of `dims` bytes under `metric` (scalar reference).
uint32_t GoldenDistance(Metric metric, const uint8_t* a, const uint8_t* b, int dims);

// Exact k-NN, 1 <= k <= kMaxK: for each query, the k train rows with the smallest distance, ascending, equal
// distances by ascending train index (cv::BFMatcher::knnMatch's order). An empty query set gives a result with 0
// queries; an empty train set gives every query k "no neighbour" slots. Throws covis::InputError for k out of
// range, mismatched dims, or dims out of range for the metric (Hamming 1..kMaxHammingBytes, L2 1..kMaxL2Dims).
KnnResult GoldenKnn(Metric metric, const DescriptorView& query, const DescriptorView& train, int k);

// Same over cv::Mat: both must be CV_8UC1 with the same number of columns (empty Mats are allowed).
KnnResult GoldenKnn(Metric metric, const cv::Mat& query, const cv::Mat& train, int k);

// A view of a CV_8UC1 Mat (throws covis::InputError otherwise; an empty Mat gives rows = 0).
DescriptorView ViewOf(const cv::Mat& descriptors, const char* what);

// Checks dims for the metric; throws covis::InputError naming `what`.
void CheckDims(Metric metric, int dims, const char* what);
void CheckK(int k);

// The OpenCV form: one vector per query holding its real neighbours (no-neighbour slots are dropped), as
// cv::BFMatcher::knnMatch returns them. distance = raw integer distance * distance_scale (Hamming: 1; quantised
// L2: 1 / scale^2 gives squared float units), or its square root when `sqrt_distance` (NORM_L2 semantics).
// trainIdx is the row in the concatenated train set; imgIdx 0.
std::vector<std::vector<cv::DMatch>> ToDMatches(const KnnResult& result, double distance_scale = 1.0,
                                                bool sqrt_distance = false);

// Float reference: exact k-NN under squared L2 on CV_32FC1 descriptors, accumulated in double (exact enough that
// quantisation, not rounding, is what differs), ties by ascending train index. distance = squared L2 as float.
// Non-finite values are refused (covis::InputError). Used to measure what quantisation costs (recall@1).
std::vector<std::vector<cv::DMatch>> FloatReferenceKnn(const cv::Mat& query, const cv::Mat& train, int k);

}  // namespace covis::match
