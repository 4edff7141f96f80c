#include "sw/orb/orb_quality.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include <opencv2/calib3d.hpp>

#include "sw/core/error.h"
#include "sw/core/text_file.h"
#include "sw/orb/orb_quality_stats.h"

namespace covis {
namespace {

cv::Point2d Apply(const cv::Matx33d& h, cv::Point2d p) {
  const cv::Vec3d q = h * cv::Vec3d(p.x, p.y, 1.0);
  return {q[0] / q[2], q[1] / q[2]};
}

RatioMatches DetectAndMatch(cv::Feature2D& features, const cv::Mat& image1, const cv::Mat& image2, double ratio,
                            int* n1, int* n2) {
  std::vector<cv::KeyPoint> k1, k2;
  cv::Mat d1, d2;
  features.detectAndCompute(image1, cv::noArray(), k1, d1);
  features.detectAndCompute(image2, cv::noArray(), k2, d2);
  *n1 = static_cast<int>(k1.size());
  *n2 = static_cast<int>(k2.size());
  return MatchWithRatio(k1, d1, k2, d2, ratio);
}

cv::UsacParams SeededRansac(int seed, double threshold, double confidence, int max_iterations) {
  cv::UsacParams params;
  params.sampler = cv::SAMPLING_UNIFORM;
  params.score = cv::SCORE_METHOD_RANSAC;
  params.loMethod = cv::LOCAL_OPTIM_NULL;
  params.threshold = threshold;
  params.confidence = confidence;
  params.maxIterations = max_iterations;
  params.isParallel = false;
  params.randomGeneratorState = seed;
  return params;
}

double RotationAngleDeg(const cv::Matx33d& r) {
  const double c = std::clamp((cv::trace(r) - 1.0) / 2.0, -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

// One relative-pose estimate: seed 0 is the classic cv::RANSAC call, seed > 0 the seeded USAC run.
double OneRelativePoseRun(const RatioMatches& m, const cv::Matx33d& K, const cv::Matx33d& r_true, int seed,
                          int* inliers) {
  *inliers = 0;
  if (m.p1.size() < 5) return std::numeric_limits<double>::infinity();
  cv::Mat inlier_mask;
  const cv::Mat e = seed <= 0
                        ? cv::findEssentialMat(m.p1, m.p2, cv::Mat(K), cv::RANSAC, 0.999, 1.0, inlier_mask)
                        : cv::findEssentialMat(m.p1, m.p2, cv::Mat(K), cv::Mat(K), cv::noArray(), cv::noArray(),
                                               inlier_mask, SeededRansac(seed, 1.0, 0.999, 1000));
  if (e.rows != 3 || e.cols != 3) return std::numeric_limits<double>::infinity();
  cv::Mat r, t;
  *inliers = cv::recoverPose(e, m.p1, m.p2, cv::Mat(K), r, t, inlier_mask);
  return RotationAngleDeg(cv::Matx33d(r).t() * r_true);
}

}  // namespace

RatioMatches MatchWithRatio(const std::vector<cv::KeyPoint>& keypoints1, const cv::Mat& descriptors1,
                            const std::vector<cv::KeyPoint>& keypoints2, const cv::Mat& descriptors2, double ratio) {
  if (descriptors1.rows != static_cast<int>(keypoints1.size()) ||
      descriptors2.rows != static_cast<int>(keypoints2.size())) {
    throw InputError("ratio matching: descriptor rows do not match the keypoint counts");
  }
  RatioMatches out;
  if (descriptors1.empty() || descriptors2.rows < 2) return out;
  cv::BFMatcher matcher(cv::NORM_HAMMING);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.knnMatch(descriptors1, descriptors2, knn, 2);
  for (const auto& m : knn) {
    if (m.size() < 2 || !(m[0].distance < ratio * m[1].distance)) continue;
    out.p1.push_back(keypoints1[m[0].queryIdx].pt);
    out.p2.push_back(keypoints2[m[0].trainIdx].pt);
  }
  return out;
}

std::vector<double> SeededRotationErrors(const RatioMatches& matches, const cv::Matx33d& K, const cv::Matx33d& r_true,
                                         int first_seed, int count, std::vector<int>* inliers) {
  if (first_seed < 1 || count < 0) {
    throw InputError("seeded relative pose: seeds must be >= 1 (got first " + std::to_string(first_seed) +
                     ", count " + std::to_string(count) + ")");
  }
  std::vector<double> errors;
  if (inliers) inliers->clear();
  for (int s = first_seed; s < first_seed + count; ++s) {
    int n = 0;
    errors.push_back(OneRelativePoseRun(matches, K, r_true, s, &n));
    if (inliers) inliers->push_back(n);
  }
  return errors;
}

HomographyPairQuality EvaluateHomographyPair(cv::Feature2D& features, const cv::Mat& image1, const cv::Mat& image2,
                                             const cv::Matx33d& h_true, double ratio, double tolerance_px,
                                             int seeds) {
  HomographyPairQuality q;
  const RatioMatches m = DetectAndMatch(features, image1, image2, ratio, &q.keypoints1, &q.keypoints2);
  q.matches = static_cast<int>(m.p1.size());
  for (size_t i = 0; i < m.p1.size(); ++i) {
    const cv::Point2d mapped = Apply(h_true, cv::Point2d(m.p1[i]));
    if (cv::norm(mapped - cv::Point2d(m.p2[i])) < tolerance_px) ++q.correct;
  }
  q.homography_error_px = std::numeric_limits<double>::infinity();
  if (m.p1.size() < 4) return q;
  auto corner_error = [&](const cv::Mat& h) {
    if (h.empty()) return std::numeric_limits<double>::infinity();
    const cv::Matx33d h_est(h);
    const double w = image1.cols, ht = image1.rows;
    double sum = 0;
    for (const cv::Point2d c : {cv::Point2d(0, 0), cv::Point2d(w, 0), cv::Point2d(w, ht), cv::Point2d(0, ht)}) {
      sum += cv::norm(Apply(h_est, c) - Apply(h_true, c));
    }
    return sum / 4;
  };
  if (seeds <= 0) {
    q.homography_error_px = corner_error(cv::findHomography(m.p1, m.p2, cv::RANSAC, 3.0));
  } else {
    std::vector<double> errors;
    for (int seed = 1; seed <= seeds; ++seed) {
      cv::Mat mask;
      errors.push_back(corner_error(cv::findHomography(m.p1, m.p2, mask, SeededRansac(seed, 3.0, 0.995, 2000))));
    }
    q.homography_error_px = MedianOf(errors);
  }
  return q;
}

cv::Matx33d LoadHomography(const std::filesystem::path& path) {
  TextFileReader in(path, "homography file", {std::size_t{1} << 20, std::size_t{4} << 10});
  std::string text, line;
  while (in.ReadLine(line)) text += line + "\n";
  std::istringstream numbers(text);
  cv::Matx33d h;
  for (int i = 0; i < 9; ++i) {
    if (!(numbers >> h.val[i])) throw InputError("homography file " + path.string() + " does not hold 9 numbers");
  }
  return h;
}

RelativePoseQuality EvaluateRelativePose(cv::Feature2D& features, const cv::Mat& image1, const cv::Mat& image2,
                                         const cv::Matx33d& K, const cv::Matx33d& r_true, double ratio,
                                         int seeds) {
  RelativePoseQuality q;
  int n1 = 0, n2 = 0;
  const RatioMatches m = DetectAndMatch(features, image1, image2, ratio, &n1, &n2);
  q.matches = static_cast<int>(m.p1.size());
  if (seeds <= 0) {
    q.rotation_error_deg = OneRelativePoseRun(m, K, r_true, 0, &q.inliers);
    return q;
  }
  std::vector<int> inliers;
  q.rotation_error_deg = MedianOf(SeededRotationErrors(m, K, r_true, 1, seeds, &inliers));
  long sum = 0;
  for (int n : inliers) sum += n;
  q.inliers = static_cast<int>(sum / seeds);
  return q;
}

std::vector<cv::Matx34d> LoadKittiPoses(const std::filesystem::path& path) {
  TextFileReader in(path, "KITTI pose file");
  std::vector<cv::Matx34d> poses;
  std::string line;
  while (in.ReadLine(line)) {
    const int number = in.line_number();
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream words(line);
    cv::Matx34d p;
    for (int i = 0; i < 12; ++i) {
      if (!(words >> p.val[i])) {
        throw InputError("KITTI pose file " + path.string() + " line " + std::to_string(number) +
                         " does not hold 12 numbers");
      }
    }
    poses.push_back(p);
  }
  return poses;
}

cv::Matx33d KittiRelativeRotation(const cv::Matx34d& pose_i, const cv::Matx34d& pose_j) {
  cv::Matx33d ri, rj;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      ri(r, c) = pose_i(r, c);
      rj(r, c) = pose_j(r, c);
    }
  return rj.t() * ri;
}

std::vector<int> RowHammingHistogram(const cv::Mat& a, const cv::Mat& b) {
  if (a.rows != b.rows || a.cols != 32 || b.cols != 32 || a.type() != CV_8U || b.type() != CV_8U) {
    throw InputError("Hamming histogram: descriptor matrices must both be N x 32 CV_8U");
  }
  std::vector<int> histogram(257, 0);
  for (int i = 0; i < a.rows; ++i) {
    histogram[static_cast<int>(cv::norm(a.row(i), b.row(i), cv::NORM_HAMMING))]++;
  }
  return histogram;
}

}  // namespace covis
