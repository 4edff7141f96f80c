// Vitis-HLS-style C-simulation testbench for orb_level_accel and orb_patch_accel (csim_design in
// hls/orb/script_level.tcl / script_patch.tcl; also built and run here as the ctest hls_orb_accel_tb). It lives with
// the tests because it compares the kernels with the golden model (sw/orb), which the hls/ layer does not include.
// Returns 0 when both kernels equal the golden model on every generated frame, 1 otherwise. Frames are generated (no
// data files): seeded noise smoothed into blobs, at an odd width, a pyramid-level pair and the edge cases of the patch
// engine.
#include <cstdint>
#include <cstdio>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "hls/common/xorshift_tb.h"
#include "sim/orb/orb_csim.h"
#include "sw/cosim/orb_hls.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/harris_score.h"
#include "sw/orb/linear_exact_resize.h"
#include "sw/orb/orb_frame_plan.h"
#include "sw/orb/orb_golden.h"

namespace {

using covis::hls_tb::Next;

cv::Mat MakeFrame(int width, int height, uint32_t seed) {
  cv::Mat img(height, width, CV_8UC1);
  uint32_t s = seed;
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) img.at<uint8_t>(y, x) = static_cast<uint8_t>(Next(&s) >> 24);
  cv::Mat smooth;
  cv::GaussianBlur(img, smooth, cv::Size(0, 0), 2.0);
  cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
  return smooth;
}

bool LevelCase(const cv::Mat& level, const char* name) {
  covis::OrbOptions options;
  const covis::OrbFramePlan plan = covis::MakeOrbFramePlan(level.size(), options);
  const auto out = covis::sim::RunOrbLevelOnImage(level, 20, 31, plan.levels[0].next_size,
                                                  covis::orb_frame::CoefWords(plan.levels[0].resize_taps));
  const auto corners = covis::DetectOrbLevelCorners(level, cv::Mat(), options);
  const bool ok = covis::orb_frame::ToFastCorners(out.corners) == corners && cv::countNonZero(out.blurred != covis::GaussianBlur7(level)) == 0 &&
                  cv::countNonZero(out.next != covis::ResizeLinearExact(level, plan.levels[0].next_size)) == 0;
  std::printf("orb_level %-12s %4dx%-4d: %5zu corners (golden %5zu): %s\n", name, level.cols, level.rows,
              out.corners.size(), corners.size(), ok ? "PASS" : "FAIL");
  return ok;
}

bool FrameCase(const cv::Mat& image, int nfeatures, const char* name) {
  covis::OrbOptions options;
  options.nfeatures = nfeatures;
  options.fast_threshold = 8;
  const covis::OrbFeatures hls = covis::ExtractOrbHls(image, cv::Mat(), options).features;
  const covis::OrbFeatures golden = covis::ExtractOrbGolden(image, cv::Mat(), options);
  const bool ok = hls.keypoints == golden.keypoints && hls.descriptors.rows == golden.descriptors.rows &&
                  cv::norm(hls.descriptors, golden.descriptors, cv::NORM_HAMMING) == 0;
  std::printf("frame     %-12s %4dx%-4d: %5zu keypoints (golden %5zu): %s\n", name, image.cols, image.rows,
              hls.keypoints.size(), golden.keypoints.size(), ok ? "PASS" : "FAIL");
  return ok;
}

}  // namespace

int main() {
  bool ok = true;
  ok &= LevelCase(MakeFrame(640, 480, 1), "blobs");
  ok &= LevelCase(MakeFrame(333, 97, 2), "odd width");
  ok &= FrameCase(MakeFrame(640, 480, 3), 1000, "blobs");
  ok &= FrameCase(MakeFrame(421, 317, 4), 500, "odd size");
  std::printf("orb_accel_tb: %s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
