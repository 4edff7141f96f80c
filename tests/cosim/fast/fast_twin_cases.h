#pragma once
// Shared checks of the FAST cosimulation suites: golden == HLS C-sim == RTL twin on one image.

#include <cstdint>
#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "sim/fast/fast_csim.h"
#include "sim/fast/fast_frame.h"
#include "sim/fast/fast_twin.h"
#include "sw/fast/fast9.h"
#include "sw/fast/fast_accel_engine.h"

namespace covis {
// Readable failure messages for corner lists (ADL finds it).
inline void PrintTo(const FastCorner& c, std::ostream* os) {
  *os << "(" << c.x << "," << c.y << ":" << static_cast<int>(c.score) << ")";
}
}  // namespace covis

namespace covis::test {

// "" when equal, else the first difference.
inline std::string FirstDifference(const std::vector<FastCorner>& a, const std::vector<FastCorner>& b) {
  const size_t n = std::min(a.size(), b.size());
  for (size_t i = 0; i < n; ++i) {
    if (!(a[i] == b[i])) {
      return "index " + std::to_string(i) + ": (" + std::to_string(a[i].x) + "," + std::to_string(a[i].y) + ":" +
             std::to_string(a[i].score) + ") vs (" + std::to_string(b[i].x) + "," + std::to_string(b[i].y) + ":" +
             std::to_string(b[i].score) + ")";
    }
  }
  if (a.size() != b.size()) return "sizes " + std::to_string(a.size()) + " vs " + std::to_string(b.size());
  return "";
}

// The design's throughput bound (a property of the RTL, not a timing): without stalls a frame takes its
// w*h pixel steps, w + 10 flush steps (the last NMS centre needs one line + one pixel beyond the frame, plus
// the 9-stage pipeline) and a handful of control cycles.
inline uint64_t FastCycleBound(int width, int height) {
  return static_cast<uint64_t>(width) * height + static_cast<uint64_t>(width) + 10 + 7;
}

// Runs all three on `gray` at `t` and expects identical corners (same order), counts, clean status and a
// well-formed stream. Returns the twin's cycle count.
inline uint64_t ExpectGoldenHlsRtlEqual(const cv::Mat& gray, int t, const sim::TwinOptions& options,
                                        sim::FastTwin* twin, const std::string& what) {
  SCOPED_TRACE(what + " " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) + " t=" + std::to_string(t));
  FastOptions fo;
  fo.threshold = t;
  const std::vector<FastCorner> golden = DetectFast9(gray, fo);
  const sim::FastAccelResult hls = sim::RunFastAccelCsim(gray, static_cast<uint32_t>(t));
  const sim::TwinResult rtl =
      twin ? twin->Run(sim::PackFrame(gray), gray.cols, gray.rows, static_cast<uint32_t>(t))
           : sim::RunFastTwin(gray, static_cast<uint32_t>(t), options);
  const std::vector<FastCorner> hls_corners = ToFastCorners(hls.corners);
  const std::vector<FastCorner> rtl_corners = ToFastCorners(rtl.corners);
  EXPECT_EQ(FirstDifference(hls_corners, golden), "") << "HLS vs golden";
  EXPECT_EQ(FirstDifference(rtl_corners, golden), "") << "RTL vs golden";
  EXPECT_EQ(FirstDifference(rtl_corners, hls_corners), "") << "RTL vs HLS";
  EXPECT_EQ(rtl.corner_count, golden.size());
  EXPECT_EQ(rtl.status, 0u);
  EXPECT_EQ(hls.status, 0u);
  EXPECT_TRUE(rtl.terminated) << rtl.stream_error;
  EXPECT_EQ(rtl.pixels_consumed, static_cast<size_t>(gray.total()));
  EXPECT_TRUE(rtl.done_seen_by_poll);
  if (options.valid_gap == 0.0 && options.backpressure == 0.0) {
    EXPECT_LE(rtl.cycles, FastCycleBound(gray.cols, gray.rows));
  } else {
    EXPECT_GE(rtl.cycles, static_cast<uint64_t>(gray.total()));
  }
  return rtl.cycles;
}

}  // namespace covis::test
