#include "sw/slam/depth_noise.h"

#include <cmath>

#include "sw/core/error.h"

namespace covis::slam {

void DepthNoiseModel::Check() const {
  if (!(std::isfinite(depth_coefficient) && depth_coefficient > 0)) throw InputError("depth noise: depth_coefficient must be positive");
  if (!(std::isfinite(pixel_sigma) && pixel_sigma > 0)) throw InputError("depth noise: pixel_sigma must be positive");
}

Eigen::Matrix3d DepthNoiseModel::PointCovariance(const Eigen::Vector3d& point, const PinholeIntrinsics& camera,
                                                 double level_scale) const {
  const double z = point.z();
  const double xn = point.x() / z, yn = point.y() / z;
  // point = z * (xn, yn, 1) with xn = (u - cx) / fx: the Jacobian with respect to (u, v, z).
  Eigen::Matrix3d j;
  j << z / camera.fx, 0, xn,
       0, z / camera.fy, yn,
       0, 0, 1;
  const double s_px = pixel_sigma * level_scale;
  const double s_z = DepthSigma(z);
  const Eigen::Vector3d variances(s_px * s_px, s_px * s_px, s_z * s_z);
  return j * variances.asDiagonal() * j.transpose();
}

}  // namespace covis::slam
