#pragma once
// Driver of the two ORB IPs (hw/ip/orb: orb_level_accel, orb_patch_accel; hls/orb) in raw terms, written only
// against the device interface and the constants generated from their register descriptions, so the same code runs
// on the board and in the twin: one level pass (source, blur and next-level buffers, resize coefficient words,
// corner records out), one patch pass (Harris or describe records for a keypoint list), and the buffers of a frame
// size. The frame schedule that uses them — level k+1 streams on orb_level while the ARM selects level k's
// keypoints and orb_patch scores and describes them — is sw/orb/orb_accel_engine.h; the C-simulation of the HLS
// kernels (sim/orb/orb_csim.h) offers the same calls, so one schedule runs on both.

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "drivers/device/device.h"
#include "drivers/orb/orb_ip.h"
#include "drivers/orb/orb_records.h"

namespace covis::drivers {

// The device-tree compatibles of the two IPs with this driver's register-map majors ("covis,orb-level-accel-1").
std::string OrbLevelAccelCompatible();
std::string OrbPatchAccelCompatible();

struct OrbDriverOptions {
  std::string level_device = "orb_level_accel";
  std::string patch_device = "orb_patch_accel";
  // Per IP run (one level pass, one Harris or describe list). Board: wall time; twin: fabric time.
  std::chrono::microseconds timeout{200'000};

  void Check() const;  // InputError naming the field
};

// One level pass as orb_level sees it.
struct OrbLevelShape {
  uint32_t width = 0, height = 0;
  // The resize of this level into the next one; 0 x 0 for the last level a frame runs (no resize).
  uint32_t next_width = 0, next_height = 0;
  std::vector<uint32_t> coef_words;  // next_width column words, then next_height row words (PackOrbResizeCoef)
  friend bool operator==(const OrbLevelShape&, const OrbLevelShape&) = default;
};

// The level passes of one frame size, in order: level k+1's image is what level k's pass writes.
struct OrbFrameShape {
  uint32_t edge = 31;  // corners are kept edge <= x < width - edge, edge <= y < height - edge
  std::vector<OrbLevelShape> levels;
  friend bool operator==(const OrbFrameShape&, const OrbFrameShape&) = default;
};

// What one IP run gave back, with the IP's CYCLES register (start to done; on the board too).
struct OrbLevelPass {
  std::vector<OrbCornerRecord> corners;  // raster order, inside the edge
  uint32_t cycles = 0;
};
struct OrbHarrisPass {
  std::vector<int64_t> scores;  // one per keypoint of the list
  uint32_t cycles = 0;
};
struct OrbDescribePass {
  std::vector<OrbDescribeRecord> records;  // one per keypoint of the list
  uint32_t cycles = 0;
};

class OrbDriver {
 public:
  // Opens both IPs and identifies them (OrbIp): the hand RTL by ID and VERSION, a Vitis export by its device-tree
  // compatible, MAX_WIDTH / MAX_HEIGHT from the node's "covis,max-width" / "covis,max-height" when the registers
  // read 0. DeviceError on a mismatch or when one is missing.
  OrbDriver(Platform& platform, const OrbDriverOptions& options);
  ~OrbDriver();

  // DeviceError when a width x height image is beyond what the IPs take (MAX_WIDTH, MAX_HEIGHT, the 12-bit
  // record fields); the caller runs such a frame elsewhere.
  void CheckImageSize(uint32_t width, uint32_t height) const;

  // The buffers of frames of `shape` (kept, and reused, while the shape stays). DeviceError when they do not fit the
  // DMA region or the IPs' 32-bit addresses: checked before a register is written.
  void Prepare(const OrbFrameShape& shape);
  // Level 0's pixels: levels[0].height rows of levels[0].width bytes, `step` bytes apart.
  void LoadImage(const uint8_t* pixels, size_t step);

  // Starts the pass of level k (FAST threshold `threshold`); WaitLevel(k) waits for it and reads its corners.
  // Level k+1's pass may start as soon as level k's is done: it reads what level k wrote. DeviceError on a timeout,
  // a status bit, or corner records that cannot be right (outside the edge, out of raster order, more than a
  // strict 3x3 suppression can leave).
  void StartLevel(int k, uint32_t threshold);
  OrbLevelPass WaitLevel(int k);

  // orb_patch on level k's image (mode 0) or its image and blur (mode 1) for `keypoints` (an empty list makes no
  // run). DeviceError on a timeout, a status bit or a describe record with non-zero padding or a bin above 63.
  OrbHarrisPass RunHarris(int k, const std::vector<OrbCornerRecord>& keypoints);
  OrbDescribePass RunDescribe(int k, const std::vector<OrbCornerRecord>& keypoints);

  // Where describe record i of level k's last describe pass was: "orb_patch_accel at 0x...: describe record i of
  // level k at 0x..." (for messages about a record whose content is wrong).
  std::string DescribeRecordPlace(int k, size_t i) const;

  // Acknowledges pending interrupts of both IPs (after the PL was reset).
  void SoftReset();

  uint32_t max_width() const { return max_width_; }
  uint32_t max_height() const { return max_height_; }
  uint32_t level_version() const { return level_->version(); }
  uint32_t patch_version() const { return patch_->version(); }
  const IdentifiedIp& level_identity() const { return level_->identity(); }
  const IdentifiedIp& patch_identity() const { return patch_->identity(); }

 private:
  struct Buffers;
  void CheckBuffer(const DmaBuffer& buffer, size_t bytes, const std::string& what) const;
  void EnsurePatchCapacity(size_t keypoints);
  const std::vector<uint8_t>& RunPatch(int k, uint32_t mode, const std::vector<OrbCornerRecord>& keypoints,
                                       uint32_t* cycles);

  Platform& platform_;
  OrbDriverOptions options_;
  std::unique_ptr<OrbIp> level_, patch_;
  uint32_t max_width_ = 0, max_height_ = 0;
  std::unique_ptr<Buffers> buffers_;
  std::vector<uint8_t> patch_out_;
};

}  // namespace covis::drivers
