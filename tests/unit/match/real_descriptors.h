#pragma once

// Real ORB descriptor pairs for the matcher tests: cv::ORB (1000 features) on graf1 x graf2..6 and on consecutive
// frames of 20 KITTI frames. Computed once per test process.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/match/knn_types.h"

namespace covis::test {

struct DescriptorPair {
  std::string name;  // "graf1-graf3", "kitti07/000008-kitti07/000016"
  cv::Mat query;
  cv::Mat train;
};

// Empty when the real data is missing (callers use COVIS_REQUIRE_DATA).
const std::vector<DescriptorPair>& RealOrbPairs();

// GoldenKnn(kHamming, pair.query, pair.train, kMaxK) of RealOrbPairs()[index], computed once per process. The
// golden order is a total order on (distance, train index), so the k-NN for a smaller k is a prefix of it.
const covis::match::KnnResult& GoldenK4(size_t index);

// The first k ranks of a result.
covis::match::KnnResult Prefix(const covis::match::KnnResult& result, int k);

// Random CV_8UC1 descriptors with values in [0, levels): few levels give many equal distances.
cv::Mat RandomDescriptors(int rows, int cols, int levels, unsigned seed);

}  // namespace covis::test
