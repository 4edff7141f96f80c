#pragma once
// Driver of the FAST accelerator (hw/ip/fast, hls/fast) with its stream DMA and video framer, written only
// against the device interface and the constants generated from hw/ip/fast/data/fast.regs.json, so the same
// code runs on the board and in the twin. It speaks pixels, registers and records (fast_records.h); the vision
// side (cv::Mat, FastCorner, the fallback to software) is sw/fast/fast_accel_engine.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "drivers/device/axi_dma.h"
#include "drivers/device/device.h"
#include "drivers/device/ip_identity.h"
#include "drivers/fast/fast_records.h"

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
  // Opens the three devices and identifies them (ip_identity.h): the hand RTL by its ID and VERSION registers, a
  // Vitis export of fast_accel by its device-tree compatible, its MAX_WIDTH from the node's "covis,max-width"
  // when the register reads 0. DeviceError on a mismatch (another bitstream, a register map this driver does not
  // know, or a node naming another IP). Leaves the IP's interrupt acknowledged, its stale events dropped and the
  // line enabled, whatever an earlier process left behind.
  FastDriver(Platform& platform, const FastDriverOptions& options);

  // FAST-9/16 + 3x3 NMS of one 8-bit grey frame on the accelerator: `height` rows of `width` pixels, rows
  // `stride` bytes apart; `threshold` goes to the THRESHOLD register as it is (the IP flags values above 255 in
  // STATUS). Returns the corner records in raster order. InputError for no pixels or a zero side; DeviceError
  // when the accelerator cannot take the frame (size limits, DMA limits) — checked before any register is
  // touched — or fails (timeout, bus/DMA error, status bits, malformed records).
  std::vector<FastRecord> Detect(const uint8_t* pixels, size_t stride, uint32_t width, uint32_t height,
                                 uint32_t threshold);

  // The IP's soft path back to a known state: DMA soft reset and the IP's interrupt acknowledged, its stale
  // events dropped, the line enabled. The FAST IP has no reset register: an IP stuck inside a frame comes back
  // only through the PL reset line (docs/drivers.md, "PL reset").
  void SoftReset();

  uint32_t version() const { return version_; }  // 0 for a Vitis export (no VERSION register)
  const IdentifiedIp& identity() const { return identity_; }
  uint32_t max_width() const { return max_width_; }
  const FastRunStats& last_run() const { return last_run_; }

 private:
  void RearmInterrupt();

  Platform& platform_;
  FastDriverOptions options_;
  std::unique_ptr<Device> accel_, dma_device_, framer_;
  std::unique_ptr<AxiDma> dma_;
  IdentifiedIp identity_;
  uint32_t version_ = 0;
  uint32_t max_width_ = 0;
  FastRunStats last_run_;
};

// The framer's identity registers (hw/top/rtl/axis_video_framer.sv).
namespace framer {
inline constexpr uint32_t kId = 0x00, kVersion = 0x04, kLineBeats = 0x08;
inline constexpr uint32_t kIdValue = 0x5646'524D, kVersionMajor = 1;
}  // namespace framer

// How the device tree names the three IPs: "covis,<IP>-<register-map major>" (hw/top/deploy/covis_pl.json gives
// every slot its compatible; the twin's slots carry the same).
std::string FastAccelCompatible();                              // "covis,fast-accel-1"
inline constexpr char kVideoFramerCompatible[] = "covis,axis-video-framer-1";

}  // namespace covis::drivers
