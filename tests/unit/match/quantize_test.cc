#include "sw/match/quantize.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "sw/core/error.h"

namespace covis::match {
namespace {

TEST(Quantize, RoundsHalfUpAndSaturates) {
  EXPECT_EQ(QuantizeValue(0.0f, 512.0), 0);
  EXPECT_EQ(QuantizeValue(1.0f / 1024.0f, 512.0), 1);   // 0.5 rounds up
  EXPECT_EQ(QuantizeValue(0.99f / 1024.0f, 512.0), 0);  // 0.495 rounds down
  EXPECT_EQ(QuantizeValue(0.25f, 512.0), 128);
  EXPECT_EQ(QuantizeValue(254.5f / 512.0f, 512.0), 255);
  EXPECT_EQ(QuantizeValue(0.9f, 512.0), 255);           // saturates
  EXPECT_EQ(QuantizeValue(-0.1f, 512.0), 0);            // negative clamps to 0
  EXPECT_EQ(QuantizeValue(1.0f, 255.0), 255);
}

TEST(Quantize, MatrixAndStats) {
  cv::Mat f = (cv::Mat_<float>(2, 3) << 0.0f, 0.25f, 0.9f, -0.5f, 0.1f, 0.5f);
  QuantizeStats stats;
  const cv::Mat q = QuantizeU8(f, QuantizeOptions{512.0}, &stats);
  ASSERT_EQ(q.type(), CV_8UC1);
  EXPECT_EQ(q.at<uint8_t>(0, 1), 128);
  EXPECT_EQ(q.at<uint8_t>(0, 2), 255);
  EXPECT_EQ(q.at<uint8_t>(1, 0), 0);
  EXPECT_EQ(q.at<uint8_t>(1, 1), 51);  // 51.2
  EXPECT_EQ(q.at<uint8_t>(1, 2), 255);  // 256 saturates
  EXPECT_EQ(stats.values, 6);
  EXPECT_EQ(stats.saturated_high, 2);
  EXPECT_EQ(stats.clamped_low, 1);
  EXPECT_TRUE(QuantizeU8(cv::Mat(), QuantizeOptions{}).empty());
}

TEST(Quantize, RejectsNonFiniteWithPosition) {
  cv::Mat f(4, 352, CV_32FC1, cv::Scalar(0.01f));
  f.at<float>(2, 17) = std::numeric_limits<float>::quiet_NaN();
  try {
    QuantizeU8(f, QuantizeOptions{});
    FAIL() << "NaN accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("descriptor 2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("dimension 17"), std::string::npos) << msg;
  }
  f.at<float>(2, 17) = std::numeric_limits<float>::infinity();
  EXPECT_THROW(QuantizeU8(f, QuantizeOptions{}), InputError);
}

TEST(Quantize, RejectsBadShapesAndOptions) {
  EXPECT_THROW(QuantizeU8(cv::Mat(2, 353, CV_32FC1, cv::Scalar(0)), QuantizeOptions{}), InputError);
  EXPECT_THROW(QuantizeU8(cv::Mat(2, 3, CV_64FC1, cv::Scalar(0)), QuantizeOptions{}), InputError);
  EXPECT_THROW(QuantizeOptions{0.0}.Check(), InputError);
  EXPECT_THROW(QuantizeOptions{-1.0}.Check(), InputError);
  EXPECT_THROW(QuantizeOptions{std::nan("")}.Check(), InputError);
  EXPECT_NO_THROW(QuantizeOptions{}.Check());
}

}  // namespace
}  // namespace covis::match
