#include "sw/slam/rigid_ransac.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "sw/core/error.h"
#include "sw/eval/alignment.h"

namespace covis::slam {

void RigidRansacOptions::Check() const {
  if (!(inlier_threshold > 0)) throw InputError("RANSAC: inlier_threshold must be positive");
  if (max_iterations < 1) throw InputError("RANSAC: max_iterations must be >= 1");
  if (!(confidence > 0 && confidence < 1)) throw InputError("RANSAC: confidence must be in (0, 1)");
  if (min_inliers < 3) throw InputError("RANSAC: min_inliers must be >= 3");
  if (!(min_sample_side >= 0)) throw InputError("RANSAC: min_sample_side must be >= 0");
}

Eigen::Isometry3d AlignRigid(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                             const std::vector<int>& indices) {
  Eigen::Matrix3Xd s(3, indices.size()), t(3, indices.size());
  for (size_t k = 0; k < indices.size(); ++k) {
    s.col(static_cast<long>(k)) = source[static_cast<size_t>(indices[k])];
    t.col(static_cast<long>(k)) = target[static_cast<size_t>(indices[k])];
  }
  const eval::Similarity a = eval::Align(s, t, eval::AlignmentKind::kSe3);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.linear() = a.rotation;
  out.translation() = a.translation;
  return out;
}

std::vector<int> RigidInliers(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                              const Eigen::Isometry3d& transform, double threshold) {
  std::vector<int> inliers;
  const double t2 = threshold * threshold;
  for (size_t i = 0; i < source.size(); ++i) {
    if ((transform * source[i] - target[i]).squaredNorm() < t2) inliers.push_back(static_cast<int>(i));
  }
  return inliers;
}

namespace {

// Rigid motions keep distances: a sample whose three pairwise distances differ between source and target by more
// than the noise of two inliers cannot be all inliers, and is rejected before the alignment.
bool PlausibleSample(const std::vector<Eigen::Vector3d>& s, const std::vector<Eigen::Vector3d>& t, const int idx[3],
                     const RigidRansacOptions& o) {
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3;
    const double ds = (s[idx[a]] - s[idx[b]]).norm();
    const double dt = (t[idx[a]] - t[idx[b]]).norm();
    if (ds < o.min_sample_side || dt < o.min_sample_side) return false;
    if (std::fabs(ds - dt) > 2 * o.inlier_threshold) return false;
  }
  return true;
}

int RequiredIterations(double inlier_fraction, double confidence, int max_iterations) {
  const double all_inliers = std::pow(inlier_fraction, 3);
  if (all_inliers >= 1) return 1;
  if (all_inliers <= 0) return max_iterations;
  const double n = std::log(1 - confidence) / std::log(1 - all_inliers);
  return static_cast<int>(std::min<double>(max_iterations, std::ceil(n)));
}

}  // namespace

RigidEstimate EstimateRigidRansac(const std::vector<Eigen::Vector3d>& source, const std::vector<Eigen::Vector3d>& target,
                                  const RigidRansacOptions& options) {
  options.Check();
  if (source.size() != target.size()) throw InputError("RANSAC: source and target differ in size");
  RigidEstimate best;
  const int n = static_cast<int>(source.size());
  if (n < std::max(3, options.min_inliers)) return best;
  std::mt19937_64 rng(options.seed);
  std::uniform_int_distribution<int> pick(0, n - 1);
  int needed = options.max_iterations;
  size_t best_count = 0;
  Eigen::Isometry3d best_model = Eigen::Isometry3d::Identity();
  int it = 0;
  for (; it < needed; ++it) {
    int idx[3] = {pick(rng), pick(rng), pick(rng)};
    if (idx[0] == idx[1] || idx[1] == idx[2] || idx[0] == idx[2]) continue;
    if (!PlausibleSample(source, target, idx, options)) continue;
    const Eigen::Isometry3d model = AlignRigid(source, target, {idx[0], idx[1], idx[2]});
    const std::vector<int> inliers = RigidInliers(source, target, model, options.inlier_threshold);
    if (inliers.size() > best_count) {
      best_count = inliers.size();
      best_model = model;
      needed = std::min(needed, RequiredIterations(static_cast<double>(best_count) / n, options.confidence, options.max_iterations));
    }
  }
  best.iterations = it;
  if (best_count < 3) return best;
  // Least squares on the inliers, re-selected under the refined motion, until the set stops growing.
  std::vector<int> inliers = RigidInliers(source, target, best_model, options.inlier_threshold);
  for (int round = 0; round < 10; ++round) {
    const Eigen::Isometry3d refined = AlignRigid(source, target, inliers);
    std::vector<int> next = RigidInliers(source, target, refined, options.inlier_threshold);
    if (next.size() < inliers.size()) break;
    best_model = refined;
    const bool same = next == inliers;
    inliers = std::move(next);
    if (same) break;
  }
  best.transform = best_model;
  best.inliers = std::move(inliers);
  best.valid = static_cast<int>(best.inliers.size()) >= options.min_inliers;
  return best;
}

}  // namespace covis::slam
