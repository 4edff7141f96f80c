// The FAST stream formats: the codec (drivers/fast/fast_records: record packing, the corner-stream decoder, frame
// packing, the driver's record checks) held to the kernel's own record packing and to the generated register
// constants, and the image-to-beats packing of the C-simulation runner and the twin.
#include "drivers/fast/fast_records.h"

#include <gtest/gtest.h>

#include "hls/fast/fast_types.h"
#include "regs/fast_regs.h"
#include "sim/fast/fast_frame.h"
#include "sw/core/error.h"
#include "sw/fast/fast_accel_engine.h"

namespace covis {
namespace {

using drivers::FastCornerDecoder;
using drivers::FastRecord;
using drivers::kFastTerminatorRecord;
using drivers::PackFastRecord;

TEST(FastCsimTest, DecoderChecksTermination) {
  {
    FastCornerDecoder d;
    d.Push(PackFastRecord(5, 6, 7), false);
    d.Push(kFastTerminatorRecord, true);
    EXPECT_TRUE(d.terminated());
    EXPECT_EQ(d.StreamError(), "");
    ASSERT_EQ(d.corners().size(), 1u);
    EXPECT_EQ(d.corners()[0], (FastRecord{5, 6, 7}));
    EXPECT_EQ(ToFastCorners(d.corners()), (std::vector<FastCorner>{{5, 6, 7}}));
  }
  {
    FastCornerDecoder d;
    d.Push(PackFastRecord(5, 6, 7), true);
    EXPECT_FALSE(d.terminated());
    EXPECT_FALSE(d.error().empty());
    EXPECT_EQ(d.StreamError(), d.error());
  }
  {
    FastCornerDecoder d;
    d.Push(kFastTerminatorRecord, false);
    EXPECT_FALSE(d.terminated());
  }
  {
    FastCornerDecoder d;
    d.Push(kFastTerminatorRecord, true);
    d.Push(PackFastRecord(1, 2, 3), false);
    EXPECT_FALSE(d.terminated());
    EXPECT_NE(d.error().find("after the terminator (data 0x03002001)"), std::string::npos) << d.error();
  }
  {
    FastCornerDecoder d;
    EXPECT_FALSE(d.terminated());
    EXPECT_EQ(d.StreamError(), "no terminator");
  }
}

TEST(FastCsimTest, PackFrameMarksFraming) {
  cv::Mat img(3, 4, CV_8UC1);
  for (int i = 0; i < 12; ++i) img.data[i] = static_cast<uint8_t>(i * 10);
  const auto beats = sim::PackFrame(img);
  ASSERT_EQ(beats.size(), 12u);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(beats[i].data, static_cast<unsigned>(i * 10));
    EXPECT_EQ(beats[i].user, i == 0);
    EXPECT_EQ(beats[i].last, i % 4 == 3);
  }
  // A view into a wider image: rows are taken from their own stride.
  cv::Mat wide(3, 9, CV_8UC1, cv::Scalar(255));
  img.copyTo(wide(cv::Rect(2, 0, 4, 3)));
  const auto view_beats = sim::PackFrame(wide(cv::Rect(2, 0, 4, 3)));
  ASSERT_EQ(view_beats.size(), 12u);
  for (int i = 0; i < 12; ++i) EXPECT_EQ(view_beats[i].data, beats[i].data) << i;
  EXPECT_THROW(sim::PackFrame(cv::Mat()), InputError);
  EXPECT_THROW(sim::PackFrame(cv::Mat(4, 4, CV_16UC1)), InputError);
}

TEST(FastCsimTest, RecordPacking) {
  const FastRecord r = drivers::UnpackFastRecord(PackFastRecord(4094, 4093, 255));
  EXPECT_EQ(r.x, 4094u);
  EXPECT_EQ(r.y, 4093u);
  EXPECT_EQ(r.score, 255u);
  EXPECT_EQ(PackFastRecord(4095, 4095, 0), kFastTerminatorRecord);
  EXPECT_TRUE(drivers::IsFastTerminator(kFastTerminatorRecord));
  EXPECT_FALSE(drivers::IsFastTerminator(PackFastRecord(4095, 4095, 1)));
}

// The kernel packs its records itself; the codec must read exactly that layout, and both must agree with the
// register description the driver and the twin are generated from.
TEST(FastCsimTest, CodecAgreesWithTheKernelAndTheRegisterMap) {
  for (const FastRecord& r : {FastRecord{3, 3, 1}, FastRecord{4094, 4093, 255}, FastRecord{17, 2048, 128}}) {
    const unsigned kernel = FastPackCorner(r.x, r.y, r.score).to_uint();
    EXPECT_EQ(kernel, PackFastRecord(r.x, r.y, r.score));
    EXPECT_EQ(drivers::UnpackFastRecord(kernel), r);
  }
  EXPECT_EQ(kFastTerminatorRecord, ::kFastTerminatorRecord);
  EXPECT_EQ(drivers::kFastMaxHeight, ::kFastMaxHeight);
  EXPECT_EQ(regs::fast::kMaxWidthDefault, kFastMaxWidth);
  EXPECT_EQ(regs::fast::kStatusBadWidth, kFastStatusBadWidth);
  EXPECT_EQ(regs::fast::kStatusBadHeight, kFastStatusBadHeight);
  EXPECT_EQ(regs::fast::kStatusBadThreshold, kFastStatusBadThreshold);
  EXPECT_EQ(regs::fast::kStatusFraming, kFastStatusFraming);
}

// The checks the driver applies to the records the DMA wrote.
TEST(FastCsimTest, ValidCornersAreInsideTheBorderScoredAndInRasterOrder) {
  const FastRecord first{3, 3, 1};
  EXPECT_TRUE(drivers::IsValidFastCorner(first, nullptr, 7, 7));
  EXPECT_FALSE(drivers::IsValidFastCorner({2, 3, 1}, nullptr, 7, 7));
  EXPECT_FALSE(drivers::IsValidFastCorner({3, 2, 1}, nullptr, 7, 7));
  EXPECT_FALSE(drivers::IsValidFastCorner({4, 3, 1}, nullptr, 7, 7));  // x + 3 reaches the right edge
  EXPECT_FALSE(drivers::IsValidFastCorner({3, 4, 1}, nullptr, 7, 7));
  EXPECT_FALSE(drivers::IsValidFastCorner({3, 3, 0}, nullptr, 7, 7));
  const FastRecord middle{10, 5, 9};
  EXPECT_TRUE(drivers::IsValidFastCorner({11, 5, 1}, &middle, 20, 20));
  EXPECT_TRUE(drivers::IsValidFastCorner({3, 6, 1}, &middle, 20, 20));
  EXPECT_FALSE(drivers::IsValidFastCorner({10, 5, 1}, &middle, 20, 20));  // a repeat
  EXPECT_FALSE(drivers::IsValidFastCorner({16, 4, 1}, &middle, 20, 20));  // an earlier line
  // One kept corner per 2x2 block at most, plus the terminator.
  EXPECT_EQ(drivers::FastMaxRecords(7, 7), 17u);
  EXPECT_EQ(drivers::FastMaxRecords(1226, 370), 613u * 185u + 1u);
}

}  // namespace
}  // namespace covis
