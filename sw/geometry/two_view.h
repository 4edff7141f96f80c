#pragma once

#include <vector>

#include <Eigen/Core>

#include "sw/geometry/triangulation.h"

namespace covis::geometry {

enum class EssentialMethod {
  kFivePoint,         // cv::findEssentialMat, Nistér five-point inside RANSAC
  kFromFundamental,   // the seeds' route: 8-point RANSAC F on normalised points, singular values set to (s, s, 0)
};

struct TwoViewOptions {
  EssentialMethod essential = EssentialMethod::kFivePoint;
  TriangulationMethod triangulation = TriangulationMethod::kOptimal;
  double ransac_threshold_px = 1.0;  // on pixels; divided by the focal length for normalised coordinates
  double ransac_confidence = 0.999;
  int min_inliers = 60;              // below this the pair is treated as degenerate
  // "Too small a baseline": the parallax_rank-th largest ray angle among the triangulated inliers must reach
  // min_median_parallax_deg (ORB-SLAM2's initialiser rule: 50 points at >= 1 deg). A median over all points
  // (parallax_rank 0) rejects forward motion, where most points are far, for many frames.
  double min_median_parallax_deg = 1.0;
  int parallax_rank = 50;
  // Also "too small a baseline": the best pure rotation explains the median epipolar inlier to within this many
  // pixels. The triangulated parallax alone cannot tell: at a few centimetres of forward motion the five-point
  // RANSAC can return a wrong E whose triangulation shows degrees of parallax that the rays do not have (KITTI 07
  // at 2500 features initialised on frames 0-1 with a "median parallax" of 1.1 deg, against 0.08 deg = 1 px of
  // rotation-free flow, and the first 40 frames were metres off). Sideways motion is partly absorbed by the
  // rotation fit, so this is a lower bound of the translation flow: 2 px = twice the default RANSAC threshold,
  // clearly above the matching noise.
  double min_rotation_free_flow_px = 2.0;
  // Also "too small a baseline": the rotation-free flow must be at least this fraction of the median parallax the
  // E solution claims (both in pixels). Below it most of that parallax is a rotation error traded for translation
  // (the bas-relief ambiguity of small baselines): KITTI 07 at 1650 features initialised on frames 0-3 with 3.1 deg
  // median parallax (39 px) against 2.2 px of rotation-free flow (0.057), and its first 40 frames were metres off.
  // Correct solutions measured 0.22-0.44 on KITTI 07 (forward motion) and 0.16-0.19 on 7-Scenes (sideways motion,
  // partly absorbed by the rotation fit); the wrong ones 0.057-0.07.
  double min_flow_to_parallax = 0.1;
  void Check() const;
};

enum class TwoViewStatus { kOk, kTooFewMatches, kDegenerate, kSmallBaseline };
const char* ToString(TwoViewStatus status);

struct TwoViewResult {
  TwoViewStatus status = TwoViewStatus::kTooFewMatches;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // x_cam1 = R x_cam0 + t, |t| = 1
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  std::vector<char> inlier;              // per input pair: E inlier, in front of both cameras, finite depth
  std::vector<Eigen::Vector3d> points;   // per input pair (camera-0 frame); meaningful where inlier
  int inliers = 0;
  int essential_inliers = 0;       // epipolar inliers of the RANSAC E, before the cheirality test
  double median_parallax_deg = 0;
  double ranked_parallax_deg = 0;  // the parallax_rank-th largest (= median when parallax_rank is 0)
  double rotation_free_flow_px = 0;  // median residual of the epipolar inliers after the best pure rotation
  double flow_to_parallax = 0;       // rotation_free_flow_px / median parallax in pixels (tan * focal length)
  double essential_seconds = 0, triangulation_seconds = 0;  // host CPU time of the two stages
};

// Relative pose of two calibrated views from normalised correspondences: E (five-point or F -> E), the four
// (R, t) solutions decided by cheirality (cv::recoverPose), then triangulation of the inliers. `focal_px` turns
// the pixel RANSAC threshold into normalised units.
TwoViewResult EstimateTwoView(const std::vector<Eigen::Vector2d>& x0, const std::vector<Eigen::Vector2d>& x1,
                              double focal_px, const TwoViewOptions& options);

// kSmallBaseline when any of the three baseline tests of `options` fails for a triangulated pair, else kOk.
TwoViewStatus BaselineStatus(const TwoViewResult& result, const TwoViewOptions& options);

}  // namespace covis::geometry
