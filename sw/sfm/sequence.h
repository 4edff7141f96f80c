#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "sw/sfm/camera.h"

namespace covis::sfm {

struct Frame {
  int index = 0;
  double stamp = 0;  // seconds
  cv::Mat gray;      // CV_8UC1
  std::string name;  // file name or "video:<n>"
};

// A source of grey frames: image folder, KITTI odometry sequence, TUM rgb.txt list, or cv::VideoCapture.
class Sequence {
 public:
  virtual ~Sequence() = default;
  // Next frame, or nullopt at the end. Throws InputError for an unreadable image (named).
  virtual std::optional<Frame> Next() = 0;
  // Calibration found with the data (KITTI calib.txt, calibration.yaml / calib.yaml in the folder), if any.
  virtual std::optional<Camera> Calibration() const = 0;
  virtual std::string Describe() const = 0;
  // Ground truth next to the data (KITTI poses.txt, TUM groundtruth.txt), empty path if none.
  virtual std::filesystem::path GroundTruth() const { return {}; }
  virtual std::filesystem::path Times() const { return {}; }
};

// Opens `source`:
//   - a folder with image_0/ (+ calib.txt, times.txt, poses.txt): KITTI odometry layout;
//   - a folder with rgb.txt: TUM list ("stamp path" per line), groundtruth.txt beside it;
//   - a folder of images (png/jpg/pgm/ppm/bmp/tif, sorted by name; stamps = index / fps);
//   - a video file, or "camera:N" for a live camera (cv::VideoCapture; stamps from the capture, else index / fps).
// `max_frames` > 0 stops after that many frames. Throws InputError when nothing usable is there.
std::unique_ptr<Sequence> OpenSequence(const std::string& source, int max_frames = 0, double fps = 10.0);

}  // namespace covis::sfm
