#include "sw/orb/orb_records.h"

#include <string>

#include "sw/core/error.h"

namespace covis {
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

std::vector<FastCorner> UnpackOrbCorners(const uint32_t* records, size_t count) {
  std::vector<FastCorner> corners(count);
  for (size_t i = 0; i < count; ++i) corners[i] = UnpackOrbCorner(records[i]);
  return corners;
}

void PackOrbDescribeRecord(const OrbDescribeRecord& record, uint8_t out[kOrbDescribeRecordBytes]) {
  PutLe32(static_cast<uint32_t>(record.m10), out);
  PutLe32(static_cast<uint32_t>(record.m01), out + 4);
  out[8] = record.angle_bin;
  for (int i = 9; i < 16; ++i) out[i] = 0;
  for (int i = 0; i < kOrbDescriptorBytes; ++i) out[16 + i] = record.descriptor[i];
}

OrbDescribeRecord UnpackOrbDescribeRecord(const uint8_t in[kOrbDescribeRecordBytes]) {
  OrbDescribeRecord record;
  record.m10 = static_cast<int32_t>(GetLe32(in));
  record.m01 = static_cast<int32_t>(GetLe32(in + 4));
  record.angle_bin = in[8];
  if (record.angle_bin >= kOrbAngleBins) {
    throw DeviceError("ORB describe record: angle bin " + std::to_string(record.angle_bin) + " is not below " +
                      std::to_string(kOrbAngleBins));
  }
  for (int i = 9; i < 16; ++i) {
    if (in[i] != 0) throw DeviceError("ORB describe record: padding byte " + std::to_string(i) + " is not zero");
  }
  for (int i = 0; i < kOrbDescriptorBytes; ++i) record.descriptor[i] = in[16 + i];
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

}  // namespace covis
