#include "sw/orb/orb_quality_stats.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "sw/core/error.h"

namespace covis {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double Ratio(double a, double b) {
  if (a == b) return 1.0;  // also +inf / +inf and 0 / 0: the two are equal
  if (b == 0) return kInf;
  return a / b;  // finite / inf = 0, inf / finite = inf
}

void CheckPaired(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) {
    throw InputError("paired comparison: " + std::to_string(a.size()) + " values against " +
                     std::to_string(b.size()));
  }
  if (a.size() < 2) throw InputError("paired comparison: needs at least 2 items, got " + std::to_string(a.size()));
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) || std::isnan(b[i])) {
      throw InputError("paired comparison: item " + std::to_string(i) + " is NaN");
    }
  }
}

// Value at fraction q of the sorted sample (linear interpolation between order statistics).
double Quantile(const std::vector<double>& sorted, double q) {
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, sorted.size() - 1);
  const double w = pos - static_cast<double>(lo);
  if (w == 0 || sorted[lo] == sorted[hi]) return sorted[lo];
  return sorted[lo] + w * (sorted[hi] - sorted[lo]);
}

}  // namespace

double MedianOf(std::vector<double> values) {
  if (values.empty()) return kInf;
  const size_t n = values.size();
  std::nth_element(values.begin(), values.begin() + n / 2, values.end());
  const double upper = values[n / 2];
  if (n % 2) return upper;
  const double lower = *std::max_element(values.begin(), values.begin() + n / 2);
  return lower == upper ? upper : 0.5 * (lower + upper);  // inf + inf stays inf, never inf - inf
}

void BootstrapOptions::Check() const {
  if (resamples < 100) throw InputError("bootstrap: resamples must be >= 100, got " + std::to_string(resamples));
  if (block < 1) throw InputError("bootstrap: block length must be >= 1, got " + std::to_string(block));
  if (!(confidence > 0 && confidence < 1)) {
    throw InputError("bootstrap: confidence must lie in (0, 1), got " + std::to_string(confidence));
  }
}

PairedComparison WilcoxonSignedRank(const std::vector<double>& a, const std::vector<double>& b) {
  CheckPaired(a, b);
  struct Diff {
    double magnitude;
    bool positive;
  };
  std::vector<Diff> d;
  for (size_t i = 0; i < a.size(); ++i) {
    if (a[i] == b[i]) continue;  // zero difference (both +inf included)
    const double x = a[i] - b[i];
    d.push_back({std::fabs(x), x > 0});
  }
  PairedComparison out;
  out.wilcoxon_n = static_cast<int>(d.size());
  if (d.empty()) return out;
  std::sort(d.begin(), d.end(), [](const Diff& p, const Diff& q) { return p.magnitude < q.magnitude; });
  const double n = static_cast<double>(d.size());
  double w_plus = 0, tie_term = 0;
  for (size_t i = 0; i < d.size();) {
    size_t j = i;
    while (j < d.size() && d[j].magnitude == d[i].magnitude) ++j;
    const double t = static_cast<double>(j - i);
    const double rank = 0.5 * static_cast<double>(i + 1 + j);  // average of ranks i+1 .. j
    for (size_t k = i; k < j; ++k)
      if (d[k].positive) w_plus += rank;
    tie_term += t * t * t - t;
    i = j;
  }
  const double mean = n * (n + 1) / 4;
  const double variance = n * (n + 1) * (2 * n + 1) / 24 - tie_term / 48;
  out.wilcoxon_w_plus = w_plus;
  if (variance <= 0) return out;
  const double excess = w_plus - mean;
  const double corrected = excess > 0 ? std::max(0.0, excess - 0.5) : std::min(0.0, excess + 0.5);
  out.wilcoxon_z = corrected / std::sqrt(variance);
  out.wilcoxon_p = std::erfc(std::fabs(out.wilcoxon_z) / std::sqrt(2.0));
  return out;
}

PairedComparison ComparePaired(const std::vector<double>& a, const std::vector<double>& b,
                               const BootstrapOptions& options) {
  options.Check();
  PairedComparison out = WilcoxonSignedRank(a, b);  // checks the input
  const size_t n = a.size();
  if (static_cast<size_t>(options.block) > n) {
    throw InputError("bootstrap: block length " + std::to_string(options.block) + " exceeds the " +
                     std::to_string(n) + " items");
  }
  out.n = static_cast<int>(n);
  out.median_a = MedianOf(a);
  out.median_b = MedianOf(b);
  out.ratio = Ratio(out.median_a, out.median_b);
  std::vector<double> item_ratios(n);
  for (size_t i = 0; i < n; ++i) {
    item_ratios[i] = Ratio(a[i], b[i]);
    if (a[i] < b[i]) ++out.a_better;
    if (a[i] == b[i]) ++out.ties;
  }
  out.median_item_ratio = MedianOf(item_ratios);

  std::mt19937_64 rng(options.seed);
  const size_t block = static_cast<size_t>(options.block);
  std::uniform_int_distribution<size_t> start(0, n - block);
  std::vector<double> ra(n), rb(n), ratios(static_cast<size_t>(options.resamples));
  for (double& r : ratios) {
    for (size_t filled = 0; filled < n;) {
      const size_t s = start(rng);
      for (size_t k = 0; k < block && filled < n; ++k, ++filled) {
        ra[filled] = a[s + k];
        rb[filled] = b[s + k];
      }
    }
    r = Ratio(MedianOf(ra), MedianOf(rb));
  }
  std::sort(ratios.begin(), ratios.end());
  const double tail = (1 - options.confidence) / 2;
  out.ci_low = Quantile(ratios, tail);
  out.ci_high = Quantile(ratios, 1 - tail);
  return out;
}

}  // namespace covis
