#include "sw/slam/rgbd_camera.h"

#include <cmath>
#include <sstream>
#include <vector>

#include "sw/core/error.h"
#include "sw/core/image_io.h"

namespace covis::slam {

void PinholeIntrinsics::Check(const std::string& what) const {
  if (!(std::isfinite(fx) && fx > 0) || !(std::isfinite(fy) && fy > 0)) {
    throw InputError(what + ": focal lengths must be positive (fx " + std::to_string(fx) + ", fy " + std::to_string(fy) + ")");
  }
  if (width < 1 || height < 1 || width > kMaxImageSide || height > kMaxImageSide) {
    throw InputError(what + ": image size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 1.." +
                     std::to_string(kMaxImageSide));
  }
  if (!(std::isfinite(cx) && std::isfinite(cy) && cx >= 0 && cy >= 0 && cx <= width && cy <= height)) {
    throw InputError(what + ": principal point (" + std::to_string(cx) + ", " + std::to_string(cy) + ") lies outside the " +
                     std::to_string(width) + "x" + std::to_string(height) + " image");
  }
}

PinholeIntrinsics ParseIntrinsics(const std::string& text, const std::string& option) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      values.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument("trailing text");
    } catch (const std::exception&) {
      throw InputError("option " + option + " expects fx,fy,cx,cy[,width,height], got '" + text + "'");
    }
  }
  if (values.size() != 4 && values.size() != 6) {
    throw InputError("option " + option + " expects 4 or 6 comma-separated numbers (fx,fy,cx,cy[,width,height]), got '" + text + "'");
  }
  PinholeIntrinsics k;
  k.fx = values[0];
  k.fy = values[1];
  k.cx = values[2];
  k.cy = values[3];
  if (values.size() == 6) {
    // Range first: casting a double beyond int's range is undefined.
    for (const double side : {values[4], values[5]}) {
      if (!(side >= 1 && side <= kMaxImageSide)) {
        throw InputError("option " + option + ": width and height must be in 1.." + std::to_string(kMaxImageSide) +
                         ", got '" + text + "'");
      }
    }
    if (values[4] != std::floor(values[4]) || values[5] != std::floor(values[5])) {
      throw InputError("option " + option + ": width and height must be whole numbers, got '" + text + "'");
    }
    k.width = static_cast<int>(values[4]);
    k.height = static_cast<int>(values[5]);
  }
  k.Check("option " + option);
  return k;
}

bool RgbdCamera::Registered() const {
  return color == depth && color_from_depth.matrix().isApprox(Eigen::Matrix4d::Identity(), 1e-12);
}

void RgbdCamera::Check() const {
  color.Check("colour intrinsics");
  depth.Check("depth intrinsics");
  if (!(std::isfinite(depth_scale) && depth_scale > 0)) throw InputError("depth scale must be positive");
  if (!(std::isfinite(min_depth) && min_depth > 0 && std::isfinite(max_depth) && max_depth > min_depth)) {
    throw InputError("depth range must satisfy 0 < min_depth < max_depth (got " + std::to_string(min_depth) + ", " +
                     std::to_string(max_depth) + ")");
  }
  const Eigen::Matrix3d r = color_from_depth.rotation();
  if (!(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-6) || !color_from_depth.translation().allFinite()) {
    throw InputError("colour-from-depth transform must be a rigid motion");
  }
}

}  // namespace covis::slam
