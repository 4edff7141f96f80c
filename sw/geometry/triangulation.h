#pragma once

#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

namespace covis::geometry {

enum class TriangulationMethod {
  kLinear,   // homogeneous DLT (cv::triangulatePoints), the seeds' method
  kOptimal,  // Hartley–Zisserman optimal correction (cv::correctMatches) onto the epipolar geometry, then DLT
};

// Triangulates correspondences between two views. x0/x1 are normalised image coordinates (K^-1 applied,
// undistorted); P0/P1 are the 3x4 [R|t] world-to-camera matrices. Returns world points (one per pair; a pair at
// infinity yields a non-finite point that callers reject).
std::vector<Eigen::Vector3d> Triangulate(const Eigen::Matrix<double, 3, 4>& P0, const Eigen::Matrix<double, 3, 4>& P1,
                                         const std::vector<Eigen::Vector2d>& x0, const std::vector<Eigen::Vector2d>& x1,
                                         TriangulationMethod method);

// Fundamental matrix of normalised coordinates (= essential matrix) for the two views: x1^T E x0 = 0.
Eigen::Matrix3d EssentialFromPoses(const Eigen::Matrix<double, 3, 4>& P0, const Eigen::Matrix<double, 3, 4>& P1);

// Angle (radians) between the two viewing rays of world point X from camera centres c0 and c1.
double ParallaxAngle(const Eigen::Vector3d& X, const Eigen::Vector3d& c0, const Eigen::Vector3d& c1);

}  // namespace covis::geometry
