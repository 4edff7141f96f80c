#include "drivers/orb/orb_records.h"

#include <string>

#include "drivers/device/errors.h"

namespace covis::drivers {
namespace {

void PutLe32(uint32_t v, uint8_t* out) {
  for (int i = 0; i < 4; ++i) out[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint32_t GetLe32(const uint8_t* in) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<uint32_t>(in[i]) << (8 * i);
  return v;
}

}  // namespace

std::vector<OrbCornerRecord> UnpackOrbCorners(const uint32_t* records, size_t count) {
  std::vector<OrbCornerRecord> corners(count);
  for (size_t i = 0; i < count; ++i) corners[i] = UnpackOrbCorner(records[i]);
  return corners;
}

std::vector<uint32_t> PackOrbCorners(const std::vector<OrbCornerRecord>& corners) {
  std::vector<uint32_t> words(corners.size());
  for (size_t i = 0; i < corners.size(); ++i) words[i] = PackOrbCorner(corners[i]);
  return words;
}

size_t FirstMisplacedOrbCorner(const std::vector<OrbCornerRecord>& corners, uint32_t width, uint32_t height,
                               uint32_t edge) {
  const int64_t w = width, h = height, e = edge;
  for (size_t i = 0; i < corners.size(); ++i) {
    const OrbCornerRecord& c = corners[i];
    const bool raster = i == 0 || c.y > corners[i - 1].y || (c.y == corners[i - 1].y && c.x > corners[i - 1].x);
    if (c.x < e || c.y < e || c.x >= w - e || c.y >= h - e || !raster) return i;
  }
  return corners.size();
}

void PackOrbDescribeRecord(const OrbDescribeRecord& record, uint8_t out[kOrbDescribeRecordBytes]) {
  PutLe32(static_cast<uint32_t>(record.m10), out);
  PutLe32(static_cast<uint32_t>(record.m01), out + 4);
  out[8] = record.angle_bin;
  for (int i = 9; i < 16; ++i) out[i] = 0;
  for (size_t i = 0; i < kOrbRecordDescriptorBytes; ++i) out[16 + i] = record.descriptor[i];
}

OrbDescribeRecord UnpackOrbDescribeRecord(const uint8_t in[kOrbDescribeRecordBytes]) {
  OrbDescribeRecord record;
  record.m10 = static_cast<int32_t>(GetLe32(in));
  record.m01 = static_cast<int32_t>(GetLe32(in + 4));
  record.angle_bin = in[8];
  if (record.angle_bin >= kOrbRecordAngleBins) {
    throw DeviceError("ORB describe record: angle bin " + std::to_string(record.angle_bin) + " is not below " +
                      std::to_string(kOrbRecordAngleBins));
  }
  for (int i = 9; i < 16; ++i) {
    if (in[i] != 0) throw DeviceError("ORB describe record: padding byte " + std::to_string(i) + " is not zero");
  }
  for (size_t i = 0; i < kOrbRecordDescriptorBytes; ++i) record.descriptor[i] = in[16 + i];
  return record;
}

void PackOrbHarrisRecord(int64_t harris, uint8_t out[kOrbHarrisRecordBytes]) {
  const uint64_t u = static_cast<uint64_t>(harris);
  PutLe32(static_cast<uint32_t>(u), out);
  PutLe32(static_cast<uint32_t>(u >> 32), out + 4);
}

int64_t UnpackOrbHarrisRecord(const uint8_t in[kOrbHarrisRecordBytes]) {
  return static_cast<int64_t>(static_cast<uint64_t>(GetLe32(in)) | (static_cast<uint64_t>(GetLe32(in + 4)) << 32));
}

}  // namespace covis::drivers
