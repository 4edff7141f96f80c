#pragma once
// The FAST kernel (hls/fast/fast_accel) run as C-simulation on the host: the same pixel beats the RTL consumes in,
// the record stream decoded by the same codec as the twin's and the driver's (drivers/fast/fast_records.h).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/fast/fast_records.h"

namespace covis::sim {

struct FastAccelResult {
  std::vector<drivers::FastRecord> corners;  // decoded records before the terminator, in stream order
  uint32_t corner_count = 0;                 // the kernel's corner_count output
  uint32_t status = 0;                       // the kernel's status output (kFastStatus* bits)
  bool terminated = false;                   // exactly one terminator with TLAST, as the last beat, none elsewhere
  std::string stream_error;                  // why `terminated` is false (empty when it is true)
  size_t pixels_consumed = 0;                // pixel beats the kernel read
};

// Runs fast_accel on `beats` with raw register values (so tests can pass bad sizes and mis-framed streams).
FastAccelResult RunFastAccelCsimRaw(const std::vector<drivers::FastPixel>& beats, uint32_t width, uint32_t height,
                                    uint32_t threshold);

// Runs fast_accel on a CV_8UC1 image (InputError for a non-8-bit-grey or empty image).
FastAccelResult RunFastAccelCsim(const cv::Mat& gray, uint32_t threshold);

}  // namespace covis::sim
