#include "drivers/orb/orb_records.h"

#include <cstring>
#include <iterator>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "drivers/device/errors.h"

namespace covis::drivers {
namespace {

TEST(OrbRecordsTest, CornerRecordLayout) {
  EXPECT_EQ(PackOrbCorner(0x123, 0x456, 0x78), 0x78456123u);
  const OrbCornerRecord c = UnpackOrbCorner(0xFFABC123u);
  EXPECT_EQ(c.x, 0x123);
  EXPECT_EQ(c.y, 0xABC);
  EXPECT_EQ(c.score, 0xFF);
  const uint32_t words[] = {PackOrbCorner(31, 40, 20), PackOrbCorner(4094, 4094, 255)};
  const auto corners = UnpackOrbCorners(words, 2);
  ASSERT_EQ(corners.size(), 2u);
  EXPECT_EQ(corners[0], (OrbCornerRecord{31, 40, 20}));
  EXPECT_EQ(corners[1], (OrbCornerRecord{4094, 4094, 255}));
  const std::vector<uint32_t> back = PackOrbCorners(corners);
  EXPECT_EQ(back, std::vector<uint32_t>(std::begin(words), std::end(words)));
  EXPECT_EQ(kOrbMaxLevelSide, 4095u);
}

TEST(OrbRecordsTest, MisplacedCornersAreFound) {
  // A 100x80 level with edge 31: x in 31..68, y in 31..48.
  const std::vector<OrbCornerRecord> good = {{31, 31, 9}, {68, 31, 9}, {40, 32, 9}, {31, 48, 9}};
  EXPECT_EQ(FirstMisplacedOrbCorner(good, 100, 80, 31), good.size());
  EXPECT_EQ(FirstMisplacedOrbCorner({}, 100, 80, 31), 0u);
  auto bad = good;
  bad[2] = {69, 32, 9};  // x = width - edge
  EXPECT_EQ(FirstMisplacedOrbCorner(bad, 100, 80, 31), 2u);
  bad = good;
  bad[3] = {31, 49, 9};  // y = height - edge
  EXPECT_EQ(FirstMisplacedOrbCorner(bad, 100, 80, 31), 3u);
  bad = good;
  std::swap(bad[0], bad[1]);  // out of raster order
  EXPECT_EQ(FirstMisplacedOrbCorner(bad, 100, 80, 31), 1u);
  bad = good;
  bad[1] = bad[0];  // a repeated corner is not after its predecessor either
  EXPECT_EQ(FirstMisplacedOrbCorner(bad, 100, 80, 31), 1u);
  EXPECT_EQ(FirstMisplacedOrbCorner({{5, 5, 1}}, 100, 80, 31), 0u);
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
}  // namespace covis::drivers
