#pragma once
// Host side of the FAST kernel: packs an image into the AXI4-Stream beats the kernel (and the RTL) consumes,
// decodes the corner-record stream it produces, and runs the kernel as C-simulation. The RTL harness reuses
// the packing and the decoder so that both see the same bytes.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "hls/fast/fast_types.h"
#include "sw/fast/fast9.h"

namespace covis {

struct FastAccelResult {
  std::vector<covis::FastCorner> corners;  // decoded records before the terminator, in stream order
  uint32_t corner_count = 0;               // the kernel's corner_count output
  uint32_t status = 0;                     // the kernel's status output (kFastStatus* bits)
  bool terminated = false;                 // exactly one terminator with TLAST, as the last beat, none elsewhere
  std::string stream_error;                // why `terminated` is false (empty when it is true)
  size_t pixels_consumed = 0;              // pixel beats the kernel read
};

// One beat per pixel, raster order, TUSER on the first pixel, TLAST at every line end. Requires CV_8UC1
// (throws covis::InputError otherwise); does not check the size against kFastMaxWidth (the kernel does).
std::vector<FastPixelBeat> PackFrame(const cv::Mat& gray);

// Consumes the corner stream one beat at a time (as a harness sees TDATA/TLAST on the port) and checks its
// framing: records with TLAST = 0, then exactly one terminator with TLAST = 1, then nothing.
class FastCornerDecoder {
 public:
  void Push(uint32_t data, bool last);
  const std::vector<covis::FastCorner>& corners() const { return corners_; }
  // True once the terminator has been seen and nothing malformed came before or after it.
  bool terminated() const { return terminated_ && error_.empty(); }
  const std::string& error() const { return error_; }

 private:
  std::vector<covis::FastCorner> corners_;
  bool terminated_ = false;
  std::string error_;
};

// Runs fast_accel on `beats` with raw register values (so tests can pass bad sizes and mis-framed streams).
FastAccelResult RunFastAccelCsimRaw(const std::vector<FastPixelBeat>& beats, uint32_t width, uint32_t height,
                                    uint32_t threshold);

// Runs fast_accel on a CV_8UC1 image (throws covis::InputError for a non-8-bit-grey or empty image).
FastAccelResult RunFastAccelCsim(const cv::Mat& gray, uint32_t threshold);

}  // namespace covis

// The host-side names, usable without the namespace (as the kernel's own types are).
using covis::FastAccelResult;
using covis::FastCornerDecoder;
using covis::PackFrame;
using covis::RunFastAccelCsim;
using covis::RunFastAccelCsimRaw;
