#pragma once
// The memory formats the two ORB IPs (orb_level_accel, orb_patch_accel) read and write, packed and unpacked in one
// place for the driver, the C-simulation harness of the HLS kernels (sim/orb), the tests and the tools.
// docs/kernels/orb.md, section "Hardware", is the contract; the HLS kernels (hls/orb) and the RTL (hw/ip/orb) use
// the same layouts, and the sizes below are the generated register headers' constants.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "regs/orb_level_regs.h"
#include "regs/orb_patch_regs.h"

namespace covis::drivers {

// Largest level side the 12-bit coordinate fields of the records (and the 16-bit resize index) hold.
inline constexpr uint32_t kOrbMaxLevelSide = regs::orb_patch::kMaxSize;

// Corner / keypoint record: {score[31:24], y[23:12], x[11:0]}, little-endian. orb_level writes corners in this
// format, in raster order; orb_patch reads keypoint lists in it (score ignored).
struct OrbCornerRecord {
  int32_t x = 0;
  int32_t y = 0;
  uint8_t score = 0;
  friend bool operator==(const OrbCornerRecord&, const OrbCornerRecord&) = default;
};
inline constexpr size_t kOrbCornerRecordBytes = regs::orb_level::kCornerRecordBytes;

inline constexpr uint32_t PackOrbCorner(uint32_t x, uint32_t y, uint32_t score) {
  return ((score & 0xFFu) << 24) | ((y & 0xFFFu) << 12) | (x & 0xFFFu);
}
inline constexpr uint32_t PackOrbCorner(const OrbCornerRecord& c) {
  return PackOrbCorner(static_cast<uint32_t>(c.x), static_cast<uint32_t>(c.y), c.score);
}
inline constexpr OrbCornerRecord UnpackOrbCorner(uint32_t record) {
  return OrbCornerRecord{static_cast<int32_t>(record & 0xFFFu), static_cast<int32_t>((record >> 12) & 0xFFFu),
                         static_cast<uint8_t>(record >> 24)};
}
std::vector<OrbCornerRecord> UnpackOrbCorners(const uint32_t* records, size_t count);
std::vector<uint32_t> PackOrbCorners(const std::vector<OrbCornerRecord>& corners);

// The index of the first corner of a level pass that cannot have come from a correct run: outside
// edge <= x < width - edge, edge <= y < height - edge, or not after its predecessor in raster order. corners.size()
// when every corner is in place.
size_t FirstMisplacedOrbCorner(const std::vector<OrbCornerRecord>& corners, uint32_t width, uint32_t height,
                               uint32_t edge);

// Resize coefficient word: {weight1[24:16], index0[15:0]}; index1 = index0 + 1 unless weight1 == 0 (then index1 =
// index0, which gives the same sum: its weight is 0). weight1 is 0..256. orb_level reads next_width column words
// followed by next_height row words.
inline constexpr size_t kOrbCoefWordBytes = regs::orb_level::kCoefWordBytes;
inline constexpr uint32_t PackOrbResizeCoef(uint32_t index0, uint32_t weight1) {
  return ((weight1 & 0x1FFu) << 16) | (index0 & 0xFFFFu);
}
inline constexpr uint32_t OrbResizeCoefIndex0(uint32_t word) { return word & 0xFFFFu; }
inline constexpr uint32_t OrbResizeCoefWeight1(uint32_t word) { return (word >> 16) & 0x1FFu; }

// orb_patch mode 0 (Harris) output: one little-endian int64 per keypoint.
inline constexpr size_t kOrbHarrisRecordBytes = regs::orb_patch::kHarrisRecordBytes;
// orb_patch mode 1 (describe) output: int32 m10, int32 m01, uint8 angle bin, 7 zero bytes, 32 descriptor bytes,
// little-endian.
inline constexpr size_t kOrbDescribeRecordBytes = regs::orb_patch::kDescribeRecordBytes;
inline constexpr size_t kOrbRecordDescriptorBytes = 32;
inline constexpr unsigned kOrbRecordAngleBins = 64;  // an angle bin is 0..63
static_assert(kOrbDescribeRecordBytes == 16 + kOrbRecordDescriptorBytes);

struct OrbDescribeRecord {
  int32_t m10 = 0;
  int32_t m01 = 0;
  uint8_t angle_bin = 0;
  uint8_t descriptor[kOrbRecordDescriptorBytes] = {};
};

void PackOrbDescribeRecord(const OrbDescribeRecord& record, uint8_t out[kOrbDescribeRecordBytes]);
// Throws DeviceError when the padding bytes are not zero or the bin is >= 64 (a record the IP cannot have written
// correctly).
OrbDescribeRecord UnpackOrbDescribeRecord(const uint8_t in[kOrbDescribeRecordBytes]);

void PackOrbHarrisRecord(int64_t harris, uint8_t out[kOrbHarrisRecordBytes]);
int64_t UnpackOrbHarrisRecord(const uint8_t in[kOrbHarrisRecordBytes]);

}  // namespace covis::drivers
