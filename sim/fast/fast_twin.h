#pragma once
// The FAST accelerator's Verilator twin: the RTL fast_accel driven only through its ports, like a board would
// drive it (AXI4-Lite register accesses, AXI4-Stream pixels in, corner records out).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/fast/fast_records.h"

namespace covis::sim {

struct TwinOptions {
  // Seeded stimulus: each cycle without a pending beat, the pixel source idles with probability `valid_gap`;
  // the corner sink drops TREADY with probability `backpressure`. Both 0 = a perfect source and sink.
  double valid_gap = 0.0;
  double backpressure = 0.0;
  uint64_t seed = 1;
  // Cycles allowed from start to done before the run fails with covis::DeviceError; 0 = derived from the frame
  // size and the stall probabilities (generous, but finite).
  uint64_t timeout_cycles = 0;
  // Period of the harness's CTRL polling over AXI4-Lite while the frame streams (cycles).
  uint32_t poll_period = 256;
  // FST waveform file; needs a build with -DCOVIS_SIM_TRACE=ON (otherwise Check() throws InputError).
  std::string trace_path;

  void Check() const;  // throws covis::InputError naming the bad field
};

struct TwinResult {
  std::vector<drivers::FastRecord> corners;  // decoded records before the terminator, in stream order
  uint32_t corner_count = 0;                 // CORNER_COUNT register
  uint32_t status = 0;                       // STATUS register (regs::fast::kStatus* bits)
  bool terminated = false;                   // exactly one terminator with TLAST, last
  std::string stream_error;                  // why not terminated
  size_t pixels_consumed = 0;                // src beats the RTL accepted
  uint64_t cycles = 0;                       // from the cycle the start write completes to the cycle ap_done is
                                             // seen (interrupt rises), at the simulated clock
  bool done_seen_by_poll = false;            // the CTRL poll saw ap_done (the interrupt and the register agree)
};

// One RTL instance, reusable across frames (so tests also cover a second frame after a first).
class FastTwin {
 public:
  explicit FastTwin(const TwinOptions& options = {});
  ~FastTwin();
  FastTwin(const FastTwin&) = delete;
  FastTwin& operator=(const FastTwin&) = delete;

  // Single AXI4-Lite transactions (the streams idle meanwhile). `resp` gets RRESP/BRESP.
  uint32_t ReadRegister(uint32_t offset, uint32_t* resp = nullptr);
  void WriteRegister(uint32_t offset, uint32_t value, uint32_t strobe = 0xF, uint32_t* resp = nullptr);
  bool Interrupt() const;
  uint64_t Cycle() const;

  // Reads ID, VERSION and MAX_WIDTH; throws covis::DeviceError on an ID or major-version mismatch.
  uint32_t CheckIdentity();

  // One frame with raw register values (so tests can pass bad sizes and mis-framed beats).
  TwinResult Run(const std::vector<drivers::FastPixel>& beats, uint32_t width, uint32_t height, uint32_t threshold);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// FAST on a CV_8UC1 image through the RTL (throws covis::InputError for an empty or non-8-bit-grey image, or one
// wider than the twin's MAX_WIDTH or taller than drivers::kFastMaxHeight).
TwinResult RunFastTwin(const cv::Mat& gray, uint32_t threshold, const TwinOptions& options = {});

}  // namespace covis::sim
