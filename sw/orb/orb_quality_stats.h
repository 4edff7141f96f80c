#pragma once

#include <cstdint>
#include <vector>

namespace covis {

// Paired statistics for the ORB quality protocols: two extractors ("a" and the reference "b") measured on the
// same list of items (frame pairs), one error per item, lower is better. Errors may be +inf (a failed estimate);
// NaN is rejected.

// Median; +inf when `values` is empty (no estimate at all is as bad as a failed one).
double MedianOf(std::vector<double> values);

// Moving-block bootstrap of the ratio median(a) / median(b): draw ceil(n / block) start indices uniformly from
// 0..n-block, concatenate the runs a[s..s+block) (and the same runs of b: the resample stays paired), truncate to
// n, and take the percentile interval of the resampled ratios. block = 1 is the ordinary paired bootstrap; a block
// longer than 1 keeps neighbouring items together, for items that share data (KITTI pairs (i, i+1) and (i+1, i+2)
// share a frame).
struct BootstrapOptions {
  int resamples = 10000;
  int block = 1;
  double confidence = 0.95;
  uint64_t seed = 1;
  void Check() const;  // InputError on resamples < 100, block < 1, confidence outside (0, 1)
};

struct PairedComparison {
  int n = 0;
  double median_a = 0;
  double median_b = 0;
  double ratio = 0;     // median_a / median_b
  double ci_low = 0;    // bootstrap interval of `ratio`
  double ci_high = 0;
  double median_item_ratio = 0;  // median over items of a_i / b_i (a paired effect size)
  int a_better = 0;              // items with a_i < b_i
  int ties = 0;                  // a_i == b_i (both +inf counts as a tie)
  // Wilcoxon signed-rank test of d_i = a_i - b_i (zero differences dropped, average ranks for tied |d|, normal
  // approximation with the tie correction of the variance and a continuity correction of 1/2): z > 0 means a tends
  // to be larger (worse); p is two-sided.
  int wilcoxon_n = 0;
  double wilcoxon_w_plus = 0;
  double wilcoxon_z = 0;
  double wilcoxon_p = 1;
};

// InputError when the sizes differ, n < 2, a value is NaN, or n < options.block.
PairedComparison ComparePaired(const std::vector<double>& a, const std::vector<double>& b,
                               const BootstrapOptions& options);

// The signed-rank part of ComparePaired alone (fields wilcoxon_* of the result, the rest left at their defaults).
PairedComparison WilcoxonSignedRank(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace covis
