// Host-side helpers of the FAST kernel: frame packing, record packing and the corner-stream decoder.
#include "hls/fast/fast_csim.h"

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis {
namespace {

TEST(FastCsimTest, DecoderChecksTermination) {
  {
    FastCornerDecoder d;
    d.Push(FastPackCorner(5, 6, 7).to_uint(), false);
    d.Push(kFastTerminatorRecord, true);
    EXPECT_TRUE(d.terminated());
    ASSERT_EQ(d.corners().size(), 1u);
    EXPECT_EQ(d.corners()[0], (FastCorner{5, 6, 7}));
  }
  {
    FastCornerDecoder d;
    d.Push(FastPackCorner(5, 6, 7).to_uint(), true);
    EXPECT_FALSE(d.terminated());
    EXPECT_FALSE(d.error().empty());
  }
  {
    FastCornerDecoder d;
    d.Push(kFastTerminatorRecord, false);
    EXPECT_FALSE(d.terminated());
  }
  {
    FastCornerDecoder d;
    d.Push(kFastTerminatorRecord, true);
    d.Push(FastPackCorner(1, 2, 3).to_uint(), false);
    EXPECT_FALSE(d.terminated());
  }
  {
    FastCornerDecoder d;
    EXPECT_FALSE(d.terminated());
  }
}

TEST(FastCsimTest, PackFrameMarksFraming) {
  cv::Mat img(3, 4, CV_8UC1);
  for (int i = 0; i < 12; ++i) img.data[i] = static_cast<uint8_t>(i * 10);
  const auto beats = PackFrame(img);
  ASSERT_EQ(beats.size(), 12u);
  for (int i = 0; i < 12; ++i) {
    EXPECT_EQ(beats[i].data.to_uint(), static_cast<unsigned>(i * 10));
    EXPECT_EQ(beats[i].user.to_uint(), i == 0 ? 1u : 0u);
    EXPECT_EQ(beats[i].last.to_uint(), i % 4 == 3 ? 1u : 0u);
  }
  EXPECT_THROW(PackFrame(cv::Mat()), InputError);
  EXPECT_THROW(PackFrame(cv::Mat(4, 4, CV_16UC1)), InputError);
}

TEST(FastCsimTest, RecordPacking) {
  const auto r = FastUnpackCorner(FastPackCorner(4094, 4093, 255).to_uint());
  EXPECT_EQ(r.x, 4094u);
  EXPECT_EQ(r.y, 4093u);
  EXPECT_EQ(r.score, 255u);
  EXPECT_EQ(FastPackCorner(4095, 4095, 0).to_uint(), kFastTerminatorRecord);
}

}  // namespace
}  // namespace covis
