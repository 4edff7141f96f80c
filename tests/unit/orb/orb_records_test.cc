#include "sw/orb/orb_records.h"

#include <cstring>

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis {
namespace {

TEST(OrbRecordsTest, CornerRecordLayout) {
  EXPECT_EQ(PackOrbCorner(0x123, 0x456, 0x78), 0x78456123u);
  const FastCorner c = UnpackOrbCorner(0xFFABC123u);
  EXPECT_EQ(c.x, 0x123);
  EXPECT_EQ(c.y, 0xABC);
  EXPECT_EQ(c.score, 0xFF);
  const uint32_t words[] = {PackOrbCorner(31, 40, 20), PackOrbCorner(4094, 4094, 255)};
  const auto corners = UnpackOrbCorners(words, 2);
  ASSERT_EQ(corners.size(), 2u);
  EXPECT_EQ(corners[0], (FastCorner{31, 40, 20}));
  EXPECT_EQ(corners[1], (FastCorner{4094, 4094, 255}));
}

TEST(OrbRecordsTest, ResizeCoefLayout) {
  const uint32_t w = PackOrbResizeCoef(532, 256);
  EXPECT_EQ(w, (256u << 16) | 532u);
  EXPECT_EQ(OrbResizeCoefIndex0(w), 532u);
  EXPECT_EQ(OrbResizeCoefWeight1(w), 256u);
  EXPECT_EQ(OrbResizeCoefWeight1(PackOrbResizeCoef(0, 0)), 0u);
}

TEST(OrbRecordsTest, DescribeRecordRoundTripAndLayout) {
  OrbDescribeRecord r;
  r.m10 = -624240;
  r.m01 = 0x0A0B0C0D;
  r.angle_bin = 63;
  for (int i = 0; i < 32; ++i) r.descriptor[i] = static_cast<uint8_t>(i * 7 + 1);
  uint8_t bytes[kOrbDescribeRecordBytes];
  PackOrbDescribeRecord(r, bytes);
  EXPECT_EQ(bytes[4], 0x0D);  // little-endian
  EXPECT_EQ(bytes[7], 0x0A);
  EXPECT_EQ(bytes[8], 63);
  for (int i = 9; i < 16; ++i) EXPECT_EQ(bytes[i], 0);
  EXPECT_EQ(bytes[16], 1);
  EXPECT_EQ(bytes[47], 31 * 7 + 1);
  const OrbDescribeRecord back = UnpackOrbDescribeRecord(bytes);
  EXPECT_EQ(back.m10, r.m10);
  EXPECT_EQ(back.m01, r.m01);
  EXPECT_EQ(back.angle_bin, r.angle_bin);
  EXPECT_EQ(0, std::memcmp(back.descriptor, r.descriptor, 32));
  bytes[12] = 1;
  EXPECT_THROW(UnpackOrbDescribeRecord(bytes), DeviceError);
  bytes[12] = 0;
  bytes[8] = 64;
  EXPECT_THROW(UnpackOrbDescribeRecord(bytes), DeviceError);
}

TEST(OrbRecordsTest, HarrisRecordRoundTrip) {
  for (int64_t h : {int64_t{0}, int64_t{-1}, int64_t{1} << 52, -(int64_t{3} << 50) + 12345}) {
    uint8_t bytes[kOrbHarrisRecordBytes];
    PackOrbHarrisRecord(h, bytes);
    EXPECT_EQ(UnpackOrbHarrisRecord(bytes), h);
  }
  uint8_t bytes[kOrbHarrisRecordBytes];
  PackOrbHarrisRecord(0x0102030405060708, bytes);
  EXPECT_EQ(bytes[0], 0x08);
  EXPECT_EQ(bytes[7], 0x01);
}

}  // namespace
}  // namespace covis
