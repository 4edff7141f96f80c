#pragma once
// One FAST check (golden, HLS C-sim, RTL twin on the same image) and the table `covis cosim fast` and
// `covis demo-fast` print.

#include <cstdint>
#include <ostream>
#include <string>

#include <opencv2/core.hpp>

#include "sim/fast/fast_twin.h"

namespace covis::cosim {

struct FastCheck {
  int width = 0;
  int height = 0;
  size_t golden_corners = 0;
  size_t hls_corners = 0;
  size_t rtl_corners = 0;
  bool equal = false;        // golden == HLS == RTL corners (same order), counts and clean status/stream
  std::string mismatch;      // what differs (empty when equal)
  uint64_t cycles = 0;       // twin cycles from start to done
};

// Runs the three models on a CV_8UC1 image; `twin` is reused (it must be idle).
FastCheck CheckFastOnImage(const cv::Mat& gray, uint32_t threshold, sim::FastTwin* twin);

// Columns: image, size, corners, golden=HLS=RTL, cycles, cycles/pixel; Finish() prints the totals, with the
// fabric time at the stated clock, and returns the exit code (1 if any row mismatched).
class FastCheckTable {
 public:
  explicit FastCheckTable(std::ostream& out, double clock_mhz = 150.0);
  void Add(const std::string& image, const FastCheck& check);
  int Finish();

 private:
  std::ostream& out_;
  double clock_mhz_;
  int rows_ = 0;
  int mismatches_ = 0;
  uint64_t cycles_ = 0;
  uint64_t pixels_ = 0;
};

}  // namespace covis::cosim
