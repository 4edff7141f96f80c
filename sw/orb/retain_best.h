#pragma once

#include <cstdint>
#include <vector>

namespace covis {

// cv::KeyPointsFilter::retainBest on integer scores: the indices of every entry whose score is >= the n-th largest
// score (so ties at the cut keep more than n), in ascending index order. n <= 0 keeps nothing; n >= size keeps all.
// This is the ARM-side selection step; the order of the result is fixed (by index), unlike OpenCV's.
std::vector<int> RetainBest(const std::vector<int64_t>& scores, int n);

}  // namespace covis
