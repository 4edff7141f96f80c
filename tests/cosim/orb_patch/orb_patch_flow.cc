#include "tests/cosim/orb_patch/orb_patch_flow.h"

#include <cstring>
#include <iostream>

#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/orb_accel_engine.h"
#include "sw/orb/orb_frame_plan.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/orb_select.h"
#include "sw/orb/orientation.h"
#include "sw/orb/steered_brief.h"

namespace covis::test {

namespace {

uint32_t RoundUp8(uint32_t v) { return (v + 7u) & ~7u; }

// Writes an 8-bit image row by row with `stride` bytes per row.
void Place(OrbPatchRtl& rtl, const cv::Mat& image, uint32_t addr, uint32_t stride) {
  for (int y = 0; y < image.rows; ++y) {
    rtl.ddr().Write(addr + static_cast<uint64_t>(y) * stride, image.ptr<uint8_t>(y), static_cast<size_t>(image.cols));
  }
}

}  // namespace

LevelSetup Upload(OrbPatchRtl& rtl, const cv::Mat& level, bool with_blur, uint32_t pad_words) {
  LevelSetup s;
  s.level = level;
  s.level_stride = RoundUp8(static_cast<uint32_t>(level.cols)) + 8 * pad_words;
  Place(rtl, level, kLevelAddr, s.level_stride);
  if (with_blur) {
    s.blur = GaussianBlur7(level);
    s.blur_stride = RoundUp8(static_cast<uint32_t>(level.cols)) + 8 * (pad_words + 1);
    Place(rtl, s.blur, kBlurAddr, s.blur_stride);
  }
  return s;
}

OrbPatchArgs ArgsFor(const LevelSetup& s, uint32_t mode, size_t count) {
  OrbPatchArgs a;
  a.mode = mode;
  a.level_addr = kLevelAddr;
  a.level_stride = s.level_stride;
  a.blur_addr = kBlurAddr;
  a.blur_stride = s.blur_stride != 0 ? s.blur_stride : s.level_stride;
  a.width = static_cast<uint32_t>(s.level.cols);
  a.height = static_cast<uint32_t>(s.level.rows);
  a.kp_addr = kKpAddr;
  a.kp_count = static_cast<uint32_t>(count);
  a.out_addr = kOutAddr;
  return a;
}

void WriteKeypoints(OrbPatchRtl& rtl, const std::vector<uint32_t>& records) {
  if (!records.empty()) {
    rtl.ddr().Write(kKpAddr, reinterpret_cast<const uint8_t*>(records.data()), records.size() * 4);
  }
}

std::vector<int64_t> RunHarris(OrbPatchRtl& rtl, const LevelSetup& s, const std::vector<uint32_t>& records,
                               OrbPatchRun* run) {
  WriteKeypoints(rtl, records);
  *run = rtl.Run(ArgsFor(s, 0, records.size()));
  std::vector<uint8_t> out(records.size() * kOrbHarrisRecordBytes);
  if (!out.empty()) rtl.ddr().Read(kOutAddr, out.data(), out.size());
  std::vector<int64_t> h(records.size());
  for (size_t i = 0; i < records.size(); ++i) h[i] = UnpackOrbHarrisRecord(&out[i * kOrbHarrisRecordBytes]);
  return h;
}

std::vector<OrbDescribeRecord> RunDescribe(OrbPatchRtl& rtl, const LevelSetup& s, const std::vector<uint32_t>& records,
                                           OrbPatchRun* run) {
  WriteKeypoints(rtl, records);
  *run = rtl.Run(ArgsFor(s, 1, records.size()));
  std::vector<uint8_t> out(records.size() * kOrbDescribeRecordBytes);
  if (!out.empty()) rtl.ddr().Read(kOutAddr, out.data(), out.size());
  std::vector<OrbDescribeRecord> d(records.size());
  for (size_t i = 0; i < records.size(); ++i) d[i] = UnpackOrbDescribeRecord(&out[i * kOrbDescribeRecordBytes]);
  return d;
}

OrbDescribeRecord GoldenDescribe(const LevelSetup& s, int x, int y) {
  OrbDescribeRecord r;
  const OrbMoments m = IntensityMoments(s.level, x, y);
  r.m10 = m.m10;
  r.m01 = m.m01;
  r.angle_bin = static_cast<uint8_t>(QuantizeOrbAngle(m.m10, m.m01));
  ComputeSteeredBrief(s.blur, x, y, r.angle_bin, r.descriptor);
  return r;
}

::testing::AssertionResult SameRecord(const OrbDescribeRecord& got, const OrbDescribeRecord& want) {
  if (got.m10 != want.m10 || got.m01 != want.m01 || got.angle_bin != want.angle_bin ||
      std::memcmp(got.descriptor, want.descriptor, kOrbDescriptorBytes) != 0) {
    int bits = 0;
    for (int i = 0; i < kOrbDescriptorBytes; ++i) bits += __builtin_popcount(got.descriptor[i] ^ want.descriptor[i]);
    return ::testing::AssertionFailure() << "m10 " << got.m10 << " vs " << want.m10 << ", m01 " << got.m01 << " vs "
                                         << want.m01 << ", bin " << int(got.angle_bin) << " vs " << int(want.angle_bin)
                                         << ", " << bits << " descriptor bits differ";
  }
  return ::testing::AssertionSuccess();
}

void Report(const std::string& what, const OrbPatchRun& run, size_t keypoints) {
  const double per = keypoints ? static_cast<double>(run.cycles) / static_cast<double>(keypoints) : 0.0;
  std::cout << "[orb_patch cycles] " << what << ": " << keypoints << " keypoints, " << run.cycles << " cycles ("
            << per << " per keypoint), " << run.bytes_read << " B read in " << run.read_bursts << " bursts, "
            << run.bytes_written << " B written\n";
  ::testing::Test::RecordProperty(what + "_cycles_per_keypoint", std::to_string(per));
}

OrbPatchRtlOptions Options(double stall, uint64_t seed) {
  OrbPatchRtlOptions o;
  o.stall_probability = stall;
  o.seed = seed;
  return o;
}

OrbFeatures ExtractWithRtl(OrbPatchRtl& rtl, const cv::Mat& gray, const OrbOptions& options, FlowCycles* cycles) {
  const OrbFramePlan plan = MakeOrbFramePlan(gray.size(), options);
  const std::vector<cv::Mat> pyramid = BuildOrbPyramid(gray, options);
  std::vector<OrbLevelOutput> levels(pyramid.size());
  for (size_t k = 0; k < pyramid.size(); ++k) {
    OrbLevelOutput& out = levels[k];
    if (!plan.levels[k].detects) continue;
    const std::vector<FastCorner> corners = DetectOrbLevelCorners(pyramid[k], cv::Mat(), options);
    const std::vector<FastCorner> candidates = SelectOrbCandidates(corners, cv::Mat(), plan.levels[k].budget);
    const LevelSetup s = Upload(rtl, pyramid[k], true, static_cast<uint32_t>(k % 3));
    OrbPatchRun run;
    const std::vector<int64_t> harris = RunHarris(rtl, s, Records(candidates), &run);
    EXPECT_EQ(run.status, 0u) << "level " << k;
    cycles->harris_cycles += run.cycles;
    cycles->harris_keypoints += candidates.size();
    cycles->bytes_read += run.bytes_read;
    out.keypoints = SelectOrbByHarris(static_cast<int>(k), candidates, harris, plan.levels[k].budget);
    out.described = orb_frame::ToDescribed(RunDescribe(rtl, s, Records(out.keypoints), &run), [k](size_t i) {
      return "describe record " + std::to_string(i) + " of level " + std::to_string(k);
    });
    EXPECT_EQ(run.status, 0u) << "level " << k;
    cycles->describe_cycles += run.cycles;
    cycles->describe_keypoints += out.keypoints.size();
    cycles->bytes_read += run.bytes_read;
  }
  return AssembleOrbFeatures(levels);
}

void ExpectSameFeatures(const OrbFeatures& got, const OrbFeatures& want, const std::string& name) {
  ASSERT_EQ(got.keypoints.size(), want.keypoints.size()) << name;
  size_t bad_kp = 0, bad_desc = 0;
  for (size_t i = 0; i < want.keypoints.size(); ++i) {
    if (!(got.keypoints[i] == want.keypoints[i])) ++bad_kp;
    if (std::memcmp(got.descriptors.ptr(static_cast<int>(i)), want.descriptors.ptr(static_cast<int>(i)),
                    kOrbDescriptorBytes) != 0) {
      ++bad_desc;
    }
  }
  EXPECT_EQ(bad_kp, 0u) << name << ": keypoints differing from ExtractOrbGolden";
  EXPECT_EQ(bad_desc, 0u) << name << ": descriptor rows differing from ExtractOrbGolden";
}

}  // namespace covis::test
