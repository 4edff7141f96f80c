#include "sw/eval/association.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace covis::eval {

Association Associate(const Trajectory& a, const Trajectory& b, double max_difference) {
  // Both lists are sorted, so the candidates of a[i] are a contiguous window of b: no quadratic scan.
  std::vector<std::tuple<double, int, int>> candidates;
  size_t lo = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    while (lo < b.size() && b[lo].stamp <= a[i].stamp - max_difference) ++lo;
    for (size_t j = lo; j < b.size() && b[j].stamp < a[i].stamp + max_difference; ++j) {
      const double d = std::abs(a[i].stamp - b[j].stamp);
      if (d < max_difference) candidates.emplace_back(d, static_cast<int>(i), static_cast<int>(j));
    }
  }
  std::sort(candidates.begin(), candidates.end());
  std::vector<bool> used_a(a.size(), false), used_b(b.size(), false);
  Association pairs;
  for (const auto& [d, i, j] : candidates) {
    if (used_a[i] || used_b[j]) continue;
    used_a[i] = used_b[j] = true;
    pairs.emplace_back(i, j);
  }
  std::sort(pairs.begin(), pairs.end());
  return pairs;
}

int ClosestIndex(const Trajectory& trajectory, double stamp) {
  auto it = std::lower_bound(trajectory.begin(), trajectory.end(), stamp,
                             [](const StampedPose& p, double t) { return p.stamp < t; });
  if (it == trajectory.end()) return static_cast<int>(trajectory.size()) - 1;
  if (it == trajectory.begin()) return 0;
  const auto prev = it - 1;
  return static_cast<int>((std::abs(prev->stamp - stamp) <= std::abs(it->stamp - stamp) ? prev : it) -
                          trajectory.begin());
}

}  // namespace covis::eval
