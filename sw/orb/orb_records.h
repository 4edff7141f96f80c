#pragma once
// The memory formats the two ORB IPs (orb_level_accel, orb_patch_accel) read and write, as the ARM side packs and
// unpacks them. docs/kernels/orb.md, section "Hardware", is the contract; the HLS kernels (hls/orb) and the RTL
// (hw/ip/orb) use the same layouts.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "sw/fast/fast9.h"
#include "sw/orb/steered_brief.h"

namespace covis {

// Corner / keypoint record: {score[31:24], y[23:12], x[11:0]}. orb_level writes corners in this format;
// orb_patch reads keypoint lists in it (score ignored).
inline constexpr uint32_t PackOrbCorner(uint32_t x, uint32_t y, uint32_t score) {
  return ((score & 0xFFu) << 24) | ((y & 0xFFFu) << 12) | (x & 0xFFFu);
}
inline FastCorner UnpackOrbCorner(uint32_t record) {
  return FastCorner{static_cast<int32_t>(record & 0xFFFu), static_cast<int32_t>((record >> 12) & 0xFFFu),
                    static_cast<uint8_t>(record >> 24)};
}
std::vector<FastCorner> UnpackOrbCorners(const uint32_t* records, size_t count);

// Largest level side the 12-bit coordinate fields and the 16-bit resize index hold.
inline constexpr int kOrbMaxLevelSide = 4095;

// Resize axis word: {weight1[24:16], index0[15:0]}; index1 = index0 + 1 unless weight1 == 0 (then index1 = index0,
// which gives the same sum: its weight is 0). weight1 is 0..256.
inline constexpr uint32_t PackOrbResizeCoef(uint32_t index0, uint32_t weight1) {
  return ((weight1 & 0x1FFu) << 16) | (index0 & 0xFFFFu);
}
inline constexpr uint32_t OrbResizeCoefIndex0(uint32_t word) { return word & 0xFFFFu; }
inline constexpr uint32_t OrbResizeCoefWeight1(uint32_t word) { return (word >> 16) & 0x1FFu; }

// orb_patch mode 0 (Harris) output: one little-endian int64 per keypoint.
inline constexpr size_t kOrbHarrisRecordBytes = 8;
// orb_patch mode 1 (describe) output: int32 m10, int32 m01, uint8 angle bin, 7 zero bytes, 32 descriptor bytes,
// little-endian.
inline constexpr size_t kOrbDescribeRecordBytes = 48;

struct OrbDescribeRecord {
  int32_t m10 = 0;
  int32_t m01 = 0;
  uint8_t angle_bin = 0;
  uint8_t descriptor[kOrbDescriptorBytes] = {};
};

void PackOrbDescribeRecord(const OrbDescribeRecord& record, uint8_t out[kOrbDescribeRecordBytes]);
// Throws DeviceError when the padding bytes are not zero or the bin is >= 64 (a record the IP cannot have written
// correctly).
OrbDescribeRecord UnpackOrbDescribeRecord(const uint8_t in[kOrbDescribeRecordBytes]);

void PackOrbHarrisRecord(int64_t harris, uint8_t out[kOrbHarrisRecordBytes]);
int64_t UnpackOrbHarrisRecord(const uint8_t in[kOrbHarrisRecordBytes]);

}  // namespace covis
