#include "sw/synth/synth_sequence.h"

#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include <opencv2/core/persistence.hpp>

#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/core/output_folder.h"
#include "sw/synth/scene.h"

namespace covis::synth {
namespace fs = std::filesystem;

void SynthOptions::Check() const {
  if (frames < 2 || frames > 100000) throw InputError("synth: --frames must be in [2, 100000]");
  if (!(fps > 0)) throw InputError("synth: fps must be positive");
  if (intrinsics.width < 16 || intrinsics.height < 16 || intrinsics.width > 8192 || intrinsics.height > 8192) {
    throw InputError("synth: image size must be in [16, 8192]");
  }
  if (!(intrinsics.fx > 0 && intrinsics.fy > 0)) throw InputError("synth: focal lengths must be positive");
}

Eigen::Isometry3d PathPose(int i, int n) {
  const double s = n > 1 ? static_cast<double>(i) / (n - 1) : 0.0;
  const Eigen::Vector3d position(1.2 * std::sin(M_PI * s), 0.15 * std::sin(2 * M_PI * s), -3.0 + 5.0 * s);
  const double yaw = 0.35 * std::sin(1.5 * M_PI * s), pitch = 0.06 * std::sin(2 * M_PI * s);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX())).toRotationMatrix();
  pose.translation() = position;
  return pose;
}

void WriteSynthSequence(const fs::path& dir, const SynthOptions& options) {
  options.Check();
  ReportFolder folder(dir, options.force,
                      {"rgb", "gray", "depth", "rgb.txt", "depth.txt", "gray.txt", "groundtruth.txt", "calibration.yaml"},
                      "synth");
  WriteSynthFiles(folder.Stage(), options);
  folder.Commit();
}

void WriteSynthFiles(const fs::path& dir, const SynthOptions& options) {
  options.Check();
  for (const char* sub : {"rgb", "gray", "depth"}) fs::create_directories(dir / sub);
  const Scene scene = MakeRoomScene(options.seed);
  std::ostringstream rgb, depth, gray, gt;
  rgb << "# covis synth: colour images\n# timestamp filename\n";
  depth << "# covis synth: depth images (16-bit PNG, metres * 5000)\n# timestamp filename\n";
  gray << "# covis synth: grey images\n# timestamp filename\n";
  gt << "# covis synth ground truth, camera-to-world, seed " << options.seed << "\n# timestamp tx ty tz qx qy qz qw\n";
  for (int i = 0; i < options.frames; ++i) {
    const double stamp = i / options.fps;
    const Eigen::Isometry3d pose = PathPose(i, options.frames);
    const View v = Render(scene, options.intrinsics, pose);
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.png", i);
    cv::Mat depth16;
    v.depth.convertTo(depth16, CV_16U, 5000.0);  // saturates beyond 13.1 m (the room is 12 m deep)
    WriteImageFile(dir / "rgb" / name, v.color);
    WriteImageFile(dir / "gray" / name, v.gray);
    WriteImageFile(dir / "depth" / name, depth16);
    char stamp_text[32];
    std::snprintf(stamp_text, sizeof(stamp_text), "%.6f", stamp);
    rgb << stamp_text << " rgb/" << name << "\n";
    depth << stamp_text << " depth/" << name << "\n";
    gray << stamp_text << " gray/" << name << "\n";
    const Eigen::Quaterniond q(pose.linear());
    gt << stamp_text << std::setprecision(9) << " " << pose.translation().x() << " " << pose.translation().y() << " "
       << pose.translation().z() << " " << q.x() << " " << q.y() << " " << q.z() << " " << q.w() << "\n";
  }
  WriteTextFileAtomically(dir / "rgb.txt", rgb.str());
  WriteTextFileAtomically(dir / "depth.txt", depth.str());
  WriteTextFileAtomically(dir / "gray.txt", gray.str());
  WriteTextFileAtomically(dir / "groundtruth.txt", gt.str());
  // FileStorage into memory, so that the file is written through a checked stream as every other.
  cv::FileStorage fs(".yaml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  const Intrinsics& in = options.intrinsics;
  fs << "image_width" << in.width << "image_height" << in.height;
  fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << in.fx, 0, in.cx, 0, in.fy, in.cy, 0, 0, 1);
  fs << "distortion_coefficients" << cv::Mat::zeros(1, 5, CV_64F);
  fs << "depth_scale" << 5000.0;
  WriteTextFileAtomically(dir / "calibration.yaml", fs.releaseAndGetString());
}

}  // namespace covis::synth
