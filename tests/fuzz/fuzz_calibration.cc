// The calibration readers: sfm::ReadCalibration (KITTI calib.txt's P0 row, or OpenCV FileStorage YAML/XML/JSON with
// camera_matrix; OpenCV parses the YAML, covis the KITTI rows and every check after it), the RGB-D intrinsics
// option (slam::ParseIntrinsics, "fx,fy,cx,cy[,w,h]") and the Oxford homography files (LoadHomography). A camera
// they return is a usable one: finite, positive focal lengths, a distortion vector OpenCV takes.
#include <cmath>
#include <string>

#include "sw/core/error.h"
#include "sw/orb/orb_quality.h"
#include "sw/sfm/camera.h"
#include "sw/slam/rgbd_camera.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text = covis::fuzz::AsText(data, size);
  const auto path = covis::fuzz::WriteScratch("calibration.yml", text);
  try {
    const covis::sfm::Camera camera = covis::sfm::ReadCalibration(path);
    Expect(std::isfinite(camera.fx) && std::isfinite(camera.fy) && camera.fx > 0 && camera.fy > 0,
           "positive finite focal lengths");
    Expect(std::isfinite(camera.cx) && std::isfinite(camera.cy), "finite principal point");
    Expect(camera.width >= 0 && camera.height >= 0, "image size unknown (0) or positive");
    Expect(camera.distortion.empty() || camera.distortion.type() == CV_64F, "distortion is CV_64F");
  } catch (const covis::InputError&) {
  }
  try {
    const covis::slam::PinholeIntrinsics k =
        covis::slam::ParseIntrinsics(std::string(text.substr(0, text.find('\n'))), "--color-intrinsics");
    Expect(k.width >= 1 && k.height >= 1 && k.fx > 0 && k.fy > 0, "checked intrinsics");
  } catch (const covis::InputError&) {
  }
  try {
    covis::LoadHomography(path);
  } catch (const covis::InputError&) {
  }
  return 0;
}
