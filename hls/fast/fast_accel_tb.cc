// Vitis-HLS-style C-simulation testbench for fast_accel (csim_design in script.tcl; also built and run here as the
// ctest fast_accel_tb). Returns 0 when the kernel's record stream equals cv::FAST(t, NMS, TYPE_9_16) — the
// reference the golden model sw/fast is held to as well — on every generated frame, 1 otherwise.
//
// Frames are generated (no data files, so the vendor flow needs nothing but this tree and OpenCV): seeded noise,
// blocky blobs with plateaus, and a frame at the maximum width, streamed exactly as the AXI4-Stream video
// convention says. The expected records are cv::FAST's keypoints in raster order, packed as the kernel packs them.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

#include "hls/common/xorshift_tb.h"
#include "hls/fast/fast_accel.h"

namespace {

using covis::hls_tb::Next;

cv::Mat MakeFrame(int width, int height, int kind, uint32_t seed) {
  cv::Mat img(height, width, CV_8UC1);
  uint32_t s = seed;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      uint8_t v = static_cast<uint8_t>(Next(&s));
      if (kind == 1) v = static_cast<uint8_t>(((x / 5 + y / 3) & 1) ? 40 + (Next(&s) & 15) : 200 - (Next(&s) & 15));
      img.at<uint8_t>(y, x) = v;
    }
  }
  return img;
}

// cv::FAST's corners (x, y, score = response) as the kernel's records, in raster order.
std::vector<unsigned> OpenCvRecords(const cv::Mat& img, unsigned threshold) {
  std::vector<cv::KeyPoint> keypoints;
  cv::FAST(img, keypoints, static_cast<int>(threshold), true, cv::FastFeatureDetector::TYPE_9_16);
  std::sort(keypoints.begin(), keypoints.end(), [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
    return a.pt.y != b.pt.y ? a.pt.y < b.pt.y : a.pt.x < b.pt.x;
  });
  std::vector<unsigned> records;
  for (const cv::KeyPoint& k : keypoints) {
    records.push_back(FastPackCorner(static_cast<unsigned>(k.pt.x), static_cast<unsigned>(k.pt.y),
                                     static_cast<unsigned>(k.response))
                          .to_uint());
  }
  return records;
}

bool RunCase(const cv::Mat& img, unsigned threshold, const char* name) {
  hls::stream<FastPixelBeat> src("src");
  hls::stream<FastCornerBeat> out("corners");
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      FastPixelBeat beat;
      beat.data = img.at<uint8_t>(y, x);
      beat.user = (x == 0 && y == 0) ? 1 : 0;
      beat.last = (x == img.cols - 1) ? 1 : 0;
      src.write(beat);
    }
  }
  ap_uint<32> count = 0, status = 0;
  fast_accel(src, out, img.cols, img.rows, threshold, count, status);

  const std::vector<unsigned> golden = OpenCvRecords(img, threshold);
  bool ok = status == 0 && src.empty() && count == golden.size();
  size_t i = 0;
  bool terminated = false;
  while (!out.empty()) {
    const FastCornerBeat beat = out.read();
    const unsigned data = beat.data.to_uint();
    if (data == kFastTerminatorRecord) {
      terminated = beat.last != 0 && out.empty();
      break;
    }
    if (beat.last != 0 || i >= golden.size() || data != golden[i]) ok = false;
    ++i;
  }
  ok = ok && terminated && i == golden.size();
  std::printf("%-24s %4dx%-4d t=%3u: %6zu corners, golden %6zu, status 0x%X: %s\n", name, img.cols, img.rows,
              threshold, i, golden.size(), status.to_uint(), ok ? "PASS" : "FAIL");
  return ok;
}

bool RunBadWidth() {
  hls::stream<FastPixelBeat> src("src");
  hls::stream<FastCornerBeat> out("corners");
  FastPixelBeat beat;
  beat.data = 0;
  src.write(beat);
  ap_uint<32> count = 7, status = 0;
  fast_accel(src, out, kFastMaxWidth + 1, 10, 20, count, status);
  const bool ok = status == kFastStatusBadWidth && count == 0 && src.size() == 1 && out.size() == 1 &&
                  out.read().data.to_uint() == kFastTerminatorRecord;
  std::printf("%-24s: %s\n", "bad width", ok ? "PASS" : "FAIL");
  return ok;
}

}  // namespace

int main() {
  bool ok = true;
  ok &= RunCase(MakeFrame(640, 480, 0, 1), 20, "noise");
  ok &= RunCase(MakeFrame(640, 480, 0, 2), 60, "noise");
  ok &= RunCase(MakeFrame(333, 97, 1, 3), 7, "blocks");
  ok &= RunCase(MakeFrame(static_cast<int>(kFastMaxWidth), 12, 0, 4), 30, "max width");
  ok &= RunCase(MakeFrame(7, 7, 0, 5), 0, "7x7");
  ok &= RunBadWidth();
  std::printf("fast_accel_tb: %s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
