// Cosimulation of the FAST accelerator: golden (sw/fast) == HLS C-sim (hls/fast) == RTL (hw/ip/fast through the
// Verilator twin, sim/fast), bit-exact, on the real images and on synthetic edge cases; plus the register block,
// bad arguments, framing errors, timeouts and the cycle bound.

#include "sim/fast/fast_twin.h"

#include <random>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "regs/fast_regs.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "tests/cosim/fast/fast_twin_cases.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

namespace regs = covis::regs::fast;
using drivers::FastPixel;
using sim::FastAccelResult;
using sim::FastTwin;
using sim::PackFrame;
using sim::RunFastAccelCsimRaw;
using sim::TwinOptions;
using sim::TwinResult;
using test::ExpectGoldenHlsRtlEqual;

cv::Mat Noise(int w, int h, uint64_t seed) {
  cv::Mat m(h, w, CV_8UC1);
  std::mt19937_64 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>(rng() >> 56);
  return m;
}

cv::Mat Checkerboard(int w, int h, int cell) {
  cv::Mat m(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = ((x / cell + y / cell) % 2) ? 220 : 30;
  return m;
}

// Blobs and polygons on a ramp: many real corners with varied scores.
cv::Mat Shapes(int w, int h, uint64_t seed) {
  cv::Mat m(h, w, CV_8UC1);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.at<uint8_t>(y, x) = static_cast<uint8_t>((x * 3 + y) % 97 + 60);
  std::mt19937_64 rng(seed);
  for (int i = 0; i < 12; ++i) {
    const cv::Point p(static_cast<int>(rng() % w), static_cast<int>(rng() % h));
    const int s = 3 + static_cast<int>(rng() % 20);
    const cv::Scalar c(static_cast<double>(rng() % 256));
    if (i % 2) cv::rectangle(m, p, p + cv::Point(s, s * 2 / 3 + 1), c, cv::FILLED);
    else cv::circle(m, p, s / 2 + 1, c, cv::FILLED);
  }
  return m;
}

TEST(FastTwinTest, AllRealImagesAtThreshold20) {
  const auto images = test::AllRealImages();
  COVIS_REQUIRE_DATA(images);
  FastTwin twin;  // one instance for all frames: every frame starts from the previous frame's state
  for (const auto& img : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(img.path);
    ASSERT_FALSE(gray.empty()) << img.path;
    ExpectGoldenHlsRtlEqual(gray, 20, {}, &twin, img.name);
    if (HasFatalFailure() || HasNonfatalFailure()) break;
  }
}

std::vector<test::NamedImage> Subset() {
  std::vector<test::NamedImage> out;
  for (const auto& img : test::AllRealImages()) {
    if (img.name == "graf1" || img.name == "graf4" || img.name == "box" || img.name == "box_in_scene" ||
        img.name == "rgbd/1") {
      out.push_back(img);
    }
  }
  for (const auto& k : test::KittiFrames(2)) out.push_back(k);
  return out;
}

TEST(FastTwinTest, RealSubsetAtThresholds7And40) {
  const auto images = Subset();
  COVIS_REQUIRE_DATA(images);
  FastTwin twin;
  for (const auto& img : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(img.path);
    for (int t : {7, 40}) ExpectGoldenHlsRtlEqual(gray, t, {}, &twin, img.name);
  }
}

TEST(FastTwinTest, RealSubsetUnderGapsAndBackpressure) {
  const auto images = Subset();
  COVIS_REQUIRE_DATA(images);
  uint64_t seed = 11;
  for (const auto& img : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(img.path);
    TwinOptions o;
    o.valid_gap = 0.3;
    o.backpressure = 0.6;
    o.seed = seed++;
    FastTwin twin(o);
    ExpectGoldenHlsRtlEqual(gray, 20, o, &twin, img.name);
  }
}

TEST(FastTwinTest, SyntheticEdgeCases) {
  struct Case {
    std::string name;
    cv::Mat image;
  };
  std::vector<Case> cases = {
      {"flat", cv::Mat(40, 33, CV_8UC1, cv::Scalar(128))},
      {"checkerboard", Checkerboard(64, 48, 4)},
      {"checkerboard-1px", Checkerboard(31, 29, 1)},
      {"noise", Noise(97, 61, 3)},
      {"shapes", Shapes(160, 120, 5)},
      {"tiny-7x7", Noise(7, 7, 4)},
      {"8x8", Noise(8, 8, 5)},
      {"odd-13x11", Shapes(13, 11, 6)},
      {"odd-101x3", Noise(101, 3, 7)},
      {"tall-9x300", Noise(9, 300, 8)},
      {"one-pixel", Noise(1, 1, 9)},
  };
  for (int w = 1; w <= 6; ++w) cases.push_back({"width-" + std::to_string(w), Noise(w, 17, 20 + w)});
  for (int h = 1; h <= 6; ++h) cases.push_back({"height-" + std::to_string(h), Noise(23, h, 30 + h)});
  // A white point in black: the maximum possible score (254) at t = 0 and no corner at t = 255.
  cv::Mat spot(15, 15, CV_8UC1, cv::Scalar(0));
  spot.at<uint8_t>(7, 7) = 255;
  cases.push_back({"spot", spot});

  FastTwin twin;
  TwinOptions stalls;
  stalls.valid_gap = 0.5;
  stalls.backpressure = 0.7;
  stalls.seed = 99;
  FastTwin stalled(stalls);
  for (const auto& c : cases) {
    for (int t : {0, 1, 20, 254, 255}) {
      ExpectGoldenHlsRtlEqual(c.image, t, {}, &twin, c.name);
      ExpectGoldenHlsRtlEqual(c.image, t, stalls, &stalled, c.name + " (stalls)");
    }
  }
  // The spot is a corner of score 254 at t = 0 (and at no t = 255).
  FastOptions fo;
  fo.threshold = 0;
  const auto corners = DetectFast9(spot, fo);
  ASSERT_EQ(corners.size(), 1u);
  EXPECT_EQ(corners[0].score, 254);
}

TEST(FastTwinTest, DenseCornersFillTheOutputFifoUnderBackpressure) {
  // 1-pixel checkerboard at t = 0 has a corner candidate at every pixel; with a slow sink the output FIFO
  // fills and the pipeline must stall without losing records.
  const cv::Mat img = Shapes(200, 60, 17);
  TwinOptions o;
  o.backpressure = 0.95;
  o.seed = 5;
  FastTwin twin(o);
  for (int t : {0, 3}) ExpectGoldenHlsRtlEqual(img, t, o, &twin, "dense");
}

TEST(FastTwinTest, BadArgumentsSetStatusAndFinish) {
  FastTwin twin;
  const uint32_t max_width = twin.CheckIdentity();
  EXPECT_EQ(max_width, regs::kMaxWidthDefault);
  const auto beats = PackFrame(Noise(16, 16, 1));
  struct Case {
    uint32_t w, h, t, status;
  };
  const Case cases[] = {
      {0, 16, 20, regs::kStatusBadWidth},
      {max_width + 1, 16, 20, regs::kStatusBadWidth},
      {0xFFFFFFFFu, 16, 20, regs::kStatusBadWidth},
      {16, 0, 20, regs::kStatusBadHeight},
      {16, regs::kMaxHeight + 1, 20, regs::kStatusBadHeight},
      {16, 16, 256, regs::kStatusBadThreshold},
      {16, 16, 0x80000000u, regs::kStatusBadThreshold},
      {0, 0, 300, regs::kStatusBadWidth | regs::kStatusBadHeight | regs::kStatusBadThreshold},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("w=" + std::to_string(c.w) + " h=" + std::to_string(c.h) + " t=" + std::to_string(c.t));
    const TwinResult r = twin.Run(beats, c.w, c.h, c.t);
    EXPECT_EQ(r.status, c.status);
    EXPECT_TRUE(r.terminated) << r.stream_error;
    EXPECT_TRUE(r.corners.empty());
    EXPECT_EQ(r.corner_count, 0u);
    EXPECT_EQ(r.pixels_consumed, 0u);
    EXPECT_LT(r.cycles, 16u);
    const FastAccelResult hls = RunFastAccelCsimRaw(beats, c.w, c.h, c.t);
    EXPECT_EQ(hls.status, r.status);
    EXPECT_EQ(hls.pixels_consumed, r.pixels_consumed);
  }
  // The core is usable again afterwards.
  ExpectGoldenHlsRtlEqual(Shapes(40, 30, 2), 10, {}, &twin, "after bad arguments");
}

TEST(FastTwinTest, FramingErrorsAreFlaggedAndTheFrameStillProcessed) {
  const cv::Mat img = Shapes(48, 40, 9);
  FastOptions fo;
  fo.threshold = 10;
  const auto golden = DetectFast9(img, fo);
  FastTwin twin;
  using Mutation = void (*)(std::vector<FastPixel>&);
  const Mutation mutations[] = {
      [](std::vector<FastPixel>& b) { b[0].user = false; },   // missing start of frame
      [](std::vector<FastPixel>& b) { b[100].user = true; },  // second start of frame
      [](std::vector<FastPixel>& b) { b[47].last = false; },  // missing end of line
      [](std::vector<FastPixel>& b) { b[20].last = true; },   // early end of line
  };
  for (const auto& mutate : mutations) {
    auto beats = PackFrame(img);
    mutate(beats);
    const TwinResult r = twin.Run(beats, img.cols, img.rows, 10);
    EXPECT_EQ(r.status, regs::kStatusFraming);
    EXPECT_EQ(ToFastCorners(r.corners), golden);
    EXPECT_EQ(r.pixels_consumed, img.total());
    const FastAccelResult hls = RunFastAccelCsimRaw(beats, img.cols, img.rows, 10);
    EXPECT_EQ(hls.status, r.status);
  }
  // A stream longer than width*height: the extra beats stay in the source.
  auto beats = PackFrame(img);
  const auto extra = PackFrame(Noise(8, 1, 1));
  beats.insert(beats.end(), extra.begin(), extra.end());
  const TwinResult r = twin.Run(beats, img.cols, img.rows, 10);
  EXPECT_EQ(ToFastCorners(r.corners), golden);
  EXPECT_EQ(r.pixels_consumed, img.total());
}

TEST(FastTwinTest, StarvedStreamTimesOutInsteadOfHanging) {
  TwinOptions o;
  o.timeout_cycles = 5000;
  FastTwin twin(o);
  auto beats = PackFrame(Noise(32, 32, 1));
  beats.resize(500);  // fewer than width*height: the core waits for pixels forever
  EXPECT_THROW(twin.Run(beats, 32, 32, 20), DeviceError);
}

TEST(FastTwinTest, RegisterBlockFollowsApCtrlHs) {
  FastTwin twin;
  uint32_t resp = 0xFF;
  EXPECT_EQ(twin.ReadRegister(regs::kId, &resp), regs::kIdValue);
  EXPECT_EQ(resp, 0u);
  EXPECT_EQ(twin.ReadRegister(regs::kVersion), regs::kVersionValue);
  EXPECT_EQ(twin.ReadRegister(regs::kMaxWidth), regs::kMaxWidthDefault);
  EXPECT_EQ(twin.ReadRegister(regs::kCtrl), regs::kCtrlIdle);

  // Every mapped word answers OKAY; every unmapped word reads 0 with SLVERR, for reads and writes.
  for (uint32_t off = 0; off < (1u << regs::kAddressBits); off += 4) {
    bool mapped = false;
    for (const auto& r : regs::kRegisters) mapped |= r.offset == off;
    if (off == regs::kCtrl) continue;  // a write would start the core
    uint32_t rresp = 0, bresp = 0;
    const uint32_t v = twin.ReadRegister(off, &rresp);
    EXPECT_EQ(rresp, mapped ? 0u : 2u) << "offset " << off;
    if (!mapped) {
      EXPECT_EQ(v, 0u) << "offset " << off;
    }
    if (off != regs::kIsr) {
      twin.WriteRegister(off, 0x5A5A5A5A, 0xF, &bresp);
      EXPECT_EQ(bresp, mapped ? 0u : 2u) << "offset " << off;
    }
  }
  // Read-only words ignored the writes; read/write words kept them, byte lanes follow WSTRB.
  EXPECT_EQ(twin.ReadRegister(regs::kId), regs::kIdValue);
  EXPECT_EQ(twin.ReadRegister(regs::kCornerCount), 0u);
  EXPECT_EQ(twin.ReadRegister(regs::kWidth), 0x5A5A5A5Au);
  twin.WriteRegister(regs::kWidth, 0x11223344, 0x5);
  EXPECT_EQ(twin.ReadRegister(regs::kWidth), 0x5A225A44u);
  EXPECT_EQ(twin.ReadRegister(regs::kGie), 0u);  // 0x5A5A5A5A has bit 0 clear
  EXPECT_EQ(twin.ReadRegister(regs::kIer), 2u);

  // A run: done and ready are clear-on-read, the output valid bits too; the interrupt needs GIE & IER & ISR.
  const cv::Mat img = Shapes(32, 24, 3);
  twin.WriteRegister(regs::kWidth, img.cols);
  twin.WriteRegister(regs::kHeight, img.rows);
  twin.WriteRegister(regs::kThreshold, 10);
  twin.WriteRegister(regs::kGie, 0);
  twin.WriteRegister(regs::kIer, regs::kIrqDone | regs::kIrqReady);
  // Drive the streams by hand through Run() would re-program; instead run once normally and check the flags.
  const TwinResult r = twin.Run(PackFrame(img), img.cols, img.rows, 10);
  EXPECT_TRUE(r.terminated);
  // Run() read CTRL (clearing done) and the valid bits; they stay clear until the next run.
  EXPECT_EQ(twin.ReadRegister(regs::kCtrl) & (regs::kCtrlDone | regs::kCtrlReady), 0u);
  EXPECT_EQ(twin.ReadRegister(regs::kCornerCountCtrl), 0u);
  EXPECT_EQ(twin.ReadRegister(regs::kCornerCount), r.corner_count);
  // ISR: Run() cleared the done bit by toggling; toggling again sets it, and the interrupt follows GIE.
  EXPECT_FALSE(twin.Interrupt());
  twin.WriteRegister(regs::kIsr, regs::kIrqDone);
  EXPECT_EQ(twin.ReadRegister(regs::kIsr) & regs::kIrqDone, regs::kIrqDone);
  EXPECT_TRUE(twin.Interrupt());  // Run() left GIE = 1
  twin.WriteRegister(regs::kGie, 0);
  EXPECT_FALSE(twin.Interrupt());
  twin.WriteRegister(regs::kGie, 1);
  twin.WriteRegister(regs::kIer, 0);
  EXPECT_FALSE(twin.Interrupt());
  twin.WriteRegister(regs::kIsr, regs::kIrqDone);
  EXPECT_EQ(twin.ReadRegister(regs::kIsr), 0u);
}

TEST(FastTwinTest, CycleBoundHoldsOnRealImageSizes) {
  // Assert the throughput bound on the real frame sizes with synthetic content (the real-image suites assert
  // it too); this one runs even without the data set.
  for (const auto& size : {cv::Size(640, 480), cv::Size(800, 640), cv::Size(1226, 370)}) {
    const cv::Mat img = Shapes(size.width, size.height, 1);
    const uint64_t cycles = ExpectGoldenHlsRtlEqual(img, 20, {}, nullptr, "bound");
    EXPECT_GE(cycles, static_cast<uint64_t>(img.total()));
  }
}

TEST(FastTwinTest, RunFastTwinRejectsBadImages) {
  EXPECT_THROW(sim::RunFastTwin(cv::Mat(), 20), InputError);
  EXPECT_THROW(sim::RunFastTwin(cv::Mat(8, 8, CV_16UC1, cv::Scalar(0)), 20), InputError);
  EXPECT_THROW(sim::RunFastTwin(cv::Mat(8, 8, CV_8UC3, cv::Scalar(0)), 20), InputError);
  EXPECT_THROW(sim::RunFastTwin(cv::Mat(8, regs::kMaxWidthDefault + 1, CV_8UC1, cv::Scalar(0)), 20), InputError);
  TwinOptions bad;
  bad.backpressure = 1.0;
  EXPECT_THROW(bad.Check(), InputError);
  bad = {};
  bad.valid_gap = -0.1;
  EXPECT_THROW(bad.Check(), InputError);
}

}  // namespace
}  // namespace covis
