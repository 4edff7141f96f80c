#include "sw/eval/metrics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "sw/core/error.h"

namespace covis::eval {

ErrorStats Stats(std::vector<double> values) {
  ErrorStats s;
  s.count = static_cast<int>(values.size());
  if (values.empty()) return s;
  double sq = 0;
  for (double v : values) sq += v * v;
  s.rmse = std::sqrt(sq / values.size());
  s.mean = std::accumulate(values.begin(), values.end(), 0.0) / values.size();
  s.max = *std::max_element(values.begin(), values.end());
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  s.median = n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
  return s;
}

void AteOptions::Check() const {
  if (!(max_time_difference > 0)) throw InputError("ATE: max time difference must be positive");
}

void RpeOptions::Check() const {
  if (!(delta > 0) || !std::isfinite(delta)) throw InputError("RPE: --delta must be a positive number of seconds");
  if (!(scale > 0) || !std::isfinite(scale)) throw InputError("RPE: scale must be positive");
}

AteResult ComputeAte(const Trajectory& estimate, const Trajectory& reference, const AteOptions& options) {
  options.Check();
  AteResult result;
  result.association = Associate(estimate, reference, options.max_time_difference);
  result.pairs = static_cast<int>(result.association.size());
  if (result.pairs < 3) {
    throw InputError("ATE: only " + std::to_string(result.pairs) +
                     " time stamps associate between estimate and reference (need 3); are these the right files?");
  }
  Eigen::Matrix3Xd est(3, result.pairs), ref(3, result.pairs);
  for (int k = 0; k < result.pairs; ++k) {
    est.col(k) = estimate[result.association[k].first].pose.translation();
    ref.col(k) = reference[result.association[k].second].pose.translation();
  }
  result.alignment = Align(est, ref, options.align);
  result.errors.resize(result.pairs);
  for (int k = 0; k < result.pairs; ++k) {
    result.errors[k] = (result.alignment.Apply(est.col(k)) - ref.col(k)).norm();
  }
  result.translation = Stats(result.errors);
  return result;
}

RpeResult ComputeRpe(const Trajectory& estimate, const Trajectory& reference, const RpeOptions& options) {
  options.Check();
  if (estimate.size() < 2 || reference.size() < 2) throw InputError("RPE: both trajectories need at least 2 poses");
  std::vector<double> spacing;
  for (size_t i = 1; i < reference.size(); ++i) spacing.push_back(reference[i].stamp - reference[i - 1].stamp);
  std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
  // numpy's median of an even count averages the two middle values.
  double median = spacing[spacing.size() / 2];
  if (spacing.size() % 2 == 0) {
    median = 0.5 * (median + *std::max_element(spacing.begin(), spacing.begin() + spacing.size() / 2));
  }
  const double max_gap = 2.0 * median;

  std::vector<double> trans, rot;
  const int last = static_cast<int>(estimate.size()) - 1;
  for (int i = 0; i < last; ++i) {
    const int j = ClosestIndex(estimate, estimate[i].stamp + options.delta);
    if (j == last) continue;
    const int gi = ClosestIndex(reference, estimate[i].stamp);
    const int gj = ClosestIndex(reference, estimate[j].stamp);
    if (std::abs(reference[gi].stamp - estimate[i].stamp) > max_gap ||
        std::abs(reference[gj].stamp - estimate[j].stamp) > max_gap) {
      continue;
    }
    Eigen::Isometry3d e = estimate[i].pose.inverse() * estimate[j].pose;
    e.translation() *= options.scale;
    const Eigen::Isometry3d g = reference[gi].pose.inverse() * reference[gj].pose;
    const Eigen::Isometry3d err = e.inverse() * g;
    trans.push_back(err.translation().norm());
    const double c = std::clamp((err.linear().trace() - 1.0) / 2.0, -1.0, 1.0);
    rot.push_back(std::acos(c) * 180.0 / M_PI);
  }
  if (trans.empty()) throw InputError("RPE: no pose pair " + std::to_string(options.delta) + " s apart overlaps the reference");
  RpeResult result;
  result.pairs = static_cast<int>(trans.size());
  result.translation = Stats(trans);
  result.rotation = Stats(rot);
  return result;
}

}  // namespace covis::eval
