#include "sw/orb/retain_best.h"

#include <algorithm>
#include <functional>

namespace covis {

std::vector<int> RetainBest(const std::vector<int64_t>& scores, int n) {
  std::vector<int> kept;
  const int size = static_cast<int>(scores.size());
  if (n <= 0) return kept;
  if (n >= size) {
    kept.resize(size);
    for (int i = 0; i < size; ++i) kept[i] = i;
    return kept;
  }
  std::vector<int64_t> sorted = scores;
  std::nth_element(sorted.begin(), sorted.begin() + (n - 1), sorted.end(), std::greater<int64_t>());
  const int64_t cut = sorted[n - 1];
  kept.reserve(n);
  for (int i = 0; i < size; ++i)
    if (scores[i] >= cut) kept.push_back(i);
  return kept;
}

}  // namespace covis
