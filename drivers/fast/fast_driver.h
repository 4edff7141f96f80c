#pragma once
// Driver of the FAST accelerator (hw/ip/fast, hls/fast) with its stream DMA and video framer, written only
// against the device interface and the constants generated from hw/ip/fast/data/fast.regs.json, so the same
// code runs on the board and in the twin.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "drivers/device/axi_dma.h"
#include "drivers/device/device.h"
#include "sw/fast/fast9.h"

namespace covis::drivers {

struct FastDriverOptions {
  std::string accel_device = "fast_accel";
  std::string dma_device = "fast_dma";
  std::string framer_device = "fast_framer";
  AxiDmaOptions dma;
  std::chrono::microseconds timeout{200'000};

  void Check() const;
};

// What one call cost on the fabric (twin only: cycles from the first register write to the last read,
// transfers included).
struct FastRunStats {
  uint64_t cycles = 0;
  double clock_hz = 0.0;
  double wall_seconds = 0.0;
  size_t corners = 0;
};

class FastDriver {
 public:
  // Opens the three devices and checks their ID and VERSION registers: DeviceError on a mismatch (another
  // bitstream, or a register map this driver does not know).
  FastDriver(Platform& platform, const FastDriverOptions& options);

  // FAST-9/16 + 3x3 NMS on the accelerator. InputError for an empty / non-CV_8UC1 image (as the golden model);
  // DeviceError when the accelerator cannot take the image (size limits, DMA limits) — checked before any
  // register is touched — or fails (timeout, bus/DMA error, status bits, malformed records).
  std::vector<FastCorner> Detect(const cv::Mat& image, const FastOptions& options);

  // The IP's soft path back to a known state: DMA soft reset (the FAST IP has no reset register).
  void SoftReset();

  uint32_t version() const { return version_; }
  uint32_t max_width() const { return max_width_; }
  const FastRunStats& last_run() const { return last_run_; }

 private:
  Platform& platform_;
  FastDriverOptions options_;
  std::unique_ptr<Device> accel_, dma_device_, framer_;
  std::unique_ptr<AxiDma> dma_;
  uint32_t version_ = 0;
  uint32_t max_width_ = 0;
  FastRunStats last_run_;
};

// The framer's identity registers (hw/top/rtl/axis_video_framer.sv).
namespace framer {
inline constexpr uint32_t kId = 0x00, kVersion = 0x04, kLineBeats = 0x08;
inline constexpr uint32_t kIdValue = 0x5646'524D, kVersionMajor = 1;
}  // namespace framer

}  // namespace covis::drivers
