#pragma once
// Shared pieces of the orb_patch_accel RTL tests: DDR layout, level upload, one run of each mode, the golden
// record, and the whole ARM-side per-level flow with the RTL as the patch engine.

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "drivers/orb/orb_records.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_options.h"
#include "tests/cosim/orb_patch/orb_patch_harness.h"

namespace covis::test {

// The IP's memory records, from the one codec.
using drivers::kOrbDescribeRecordBytes;
using drivers::kOrbHarrisRecordBytes;
using drivers::OrbDescribeRecord;
using drivers::PackOrbCorner;
using drivers::UnpackOrbDescribeRecord;
using drivers::UnpackOrbHarrisRecord;

inline constexpr uint32_t kBase = 0x1000'0000;  // DdrOptions default base
inline constexpr uint32_t kLevelAddr = kBase;
inline constexpr uint32_t kBlurAddr = kBase + (16u << 20);
// Keypoint list and records start near a page end so bursts and records straddle 4 KiB boundaries.
inline constexpr uint32_t kKpAddr = kBase + (32u << 20) + 4096 - 40;
inline constexpr uint32_t kOutAddr = kBase + (40u << 20) + 4096 - 56;

struct LevelSetup {
  cv::Mat level, blur;
  uint32_t level_stride = 0, blur_stride = 0;
};

// Uploads a level (and, with_blur, GaussianBlur7 of it) with strides padded by `pad_words` 8-byte words.
LevelSetup Upload(OrbPatchRtl& rtl, const cv::Mat& level, bool with_blur, uint32_t pad_words);
OrbPatchArgs ArgsFor(const LevelSetup& s, uint32_t mode, size_t count);
void WriteKeypoints(OrbPatchRtl& rtl, const std::vector<uint32_t>& records);

// Keypoint records of points with .x / .y; the ignored score byte is filled with noise.
template <typename P>
std::vector<uint32_t> Records(const std::vector<P>& points) {
  std::vector<uint32_t> r;
  r.reserve(points.size());
  uint32_t noise = 0x5A;
  for (const P& p : points) {
    r.push_back(PackOrbCorner(static_cast<uint32_t>(p.x), static_cast<uint32_t>(p.y), noise));
    noise = noise * 13 + 7;
  }
  return r;
}

std::vector<int64_t> RunHarris(OrbPatchRtl& rtl, const LevelSetup& s, const std::vector<uint32_t>& records,
                               OrbPatchRun* run);
std::vector<OrbDescribeRecord> RunDescribe(OrbPatchRtl& rtl, const LevelSetup& s,
                                           const std::vector<uint32_t>& records, OrbPatchRun* run);
OrbDescribeRecord GoldenDescribe(const LevelSetup& s, int x, int y);
::testing::AssertionResult SameRecord(const OrbDescribeRecord& got, const OrbDescribeRecord& want);
void Report(const std::string& what, const OrbPatchRun& run, size_t keypoints);
OrbPatchRtlOptions Options(double stall, uint64_t seed);

struct FlowCycles {
  uint64_t harris_cycles = 0, describe_cycles = 0;
  size_t harris_keypoints = 0, describe_keypoints = 0;
  uint64_t bytes_read = 0;
};
// Per level: DetectOrbLevelCorners (standing in for orb_level) -> SelectOrbCandidates -> RTL mode 0 ->
// SelectOrbByHarris -> RTL mode 1; then AssembleOrbFeatures. Adds the RTL's cycles to *cycles.
OrbFeatures ExtractWithRtl(OrbPatchRtl& rtl, const cv::Mat& gray, const OrbOptions& options, FlowCycles* cycles);
void ExpectSameFeatures(const OrbFeatures& got, const OrbFeatures& want, const std::string& name);

}  // namespace covis::test
