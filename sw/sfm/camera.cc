#include "sw/sfm/camera.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include <opencv2/calib3d.hpp>

#include "sw/core/error.h"
#include "sw/core/file_storage_checks.h"
#include "sw/core/image_io.h"
#include "sw/core/text_file.h"

namespace covis::sfm {

cv::Mat Camera::K() const { return (cv::Mat_<double>(3, 3) << fx, 0, cx, 0, fy, cy, 0, 0, 1); }

bool Camera::HasDistortion() const { return !distortion.empty() && cv::countNonZero(distortion != 0) > 0; }

std::vector<cv::Point2f> Camera::Undistort(const std::vector<cv::Point2f>& pixels) const {
  if (!HasDistortion() || pixels.empty()) return pixels;
  std::vector<cv::Point2f> out;
  cv::undistortPoints(pixels, out, K(), distortion, cv::noArray(), K());
  return out;
}

void Camera::Check() const {
  for (double v : {fx, fy, cx, cy}) {
    if (!std::isfinite(v)) throw InputError("camera: non-finite intrinsic");
  }
  if (!(fx > 0 && fy > 0)) throw InputError("camera: focal lengths must be positive (fx=" + std::to_string(fx) + ", fy=" + std::to_string(fy) + ")");
  if (!distortion.empty()) {
    const int n = static_cast<int>(distortion.total());
    if (n != 4 && n != 5 && n != 8 && n != 12 && n != 14) {
      throw InputError("camera: distortion_coefficients must have 4, 5, 8, 12 or 14 entries, has " + std::to_string(n));
    }
  }
}

Camera ReadKittiCalib(const std::filesystem::path& path) {
  TextFileReader in(path, "calibration file");
  std::string line;
  while (in.ReadLine(line)) {
    if (line.rfind("P0:", 0) != 0) continue;
    std::istringstream words(line.substr(3));
    double p[12];
    for (double& v : p) {
      if (!(words >> v)) throw InputError(path.string() + ": the P0 row needs 12 numbers");
    }
    Camera cam;
    cam.fx = p[0];
    cam.cx = p[2];
    cam.fy = p[5];
    cam.cy = p[6];
    cam.Check();
    return cam;
  }
  throw InputError(path.string() + ": no 'P0:' row (KITTI calib.txt expected)");
}

Camera ReadOpenCvCalib(const std::filesystem::path& path) {
  CheckFileStorageText(path, "calibration file " + path.string());
  cv::FileStorage fs;
  try {
    if (!fs.open(path.string(), cv::FileStorage::READ)) throw InputError("cannot open calibration file " + path.string());
  } catch (const cv::Exception& e) {
    throw InputError("calibration file " + path.string() + " is not OpenCV YAML/XML: " + e.err);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    // OpenCV's YAML parser lets std::length_error and the like escape on some corrupt files.
    throw InputError("calibration file " + path.string() + " is not OpenCV YAML/XML: " + e.what());
  }
  cv::Mat K, dist;
  double width = 0, height = 0;
  try {
    CheckMatrixNode(fs["camera_matrix"], path.string() + ": camera_matrix");
    CheckMatrixNode(fs["distortion_coefficients"], path.string() + ": distortion_coefficients");
    fs["camera_matrix"] >> K;
    fs["distortion_coefficients"] >> dist;
    // As doubles: OpenCV's int conversion of a real beyond int's range is undefined.
    if (!fs["image_width"].empty()) fs["image_width"] >> width;
    if (!fs["image_height"].empty()) fs["image_height"] >> height;
  } catch (const cv::Exception& e) {
    // A node of the wrong kind, or a file of several YAML documents one of which is no map (operator[] asserts).
    throw InputError("calibration file " + path.string() + " holds a malformed node: " + e.err);
  }
  if (K.rows != 3 || K.cols != 3 || K.channels() != 1) throw InputError(path.string() + ": camera_matrix (3x3) missing");
  K.convertTo(K, CV_64F);
  Camera cam;
  cam.fx = K.at<double>(0, 0);
  cam.fy = K.at<double>(1, 1);
  cam.cx = K.at<double>(0, 2);
  cam.cy = K.at<double>(1, 2);
  if (!dist.empty()) {
    dist.convertTo(cam.distortion, CV_64F);
    cam.distortion = cam.distortion.reshape(1, 1);
  }
  for (const double side : {width, height}) {
    if (!(side >= 0 && side <= kMaxImageSide && side == std::floor(side))) {
      throw InputError(path.string() + ": image_width and image_height must be whole numbers in 0.." +
                       std::to_string(kMaxImageSide));
    }
  }
  cam.width = static_cast<int>(width);
  cam.height = static_cast<int>(height);
  try {
    cam.Check();
  } catch (const InputError& e) {
    throw InputError(path.string() + ": " + e.what());
  }
  return cam;
}

Camera ReadCalibration(const std::filesystem::path& path) {
  // The whole file once within the limits, so that cv::FileStorage below gets no unbounded file either.
  TextFileReader in(path, "calibration file", {std::size_t{16} << 20, std::size_t{64} << 10});
  std::string first, line;
  in.ReadLine(first);
  while (in.ReadLine(line)) {
  }
  if (first.rfind("P0:", 0) == 0) return ReadKittiCalib(path);
  return ReadOpenCvCalib(path);
}

}  // namespace covis::sfm
