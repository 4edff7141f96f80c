#include "sw/orb/orb_select.h"

#include <cstring>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "sw/core/error.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/harris_score.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/orb_accel_engine.h"
#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

std::vector<test::NamedImage> Subset() {
  std::vector<test::NamedImage> out;
  for (const auto& image : test::AllRealImages()) {
    if (image.name == "graf1" || image.name == "graf4" || image.name == "box_in_scene" || image.name == "rgbd/1" ||
        image.name == "kitti07/000040") {
      out.push_back(image);
    }
  }
  return out;
}

// The accelerated path as the driver runs it, with every IP output replaced by its golden phase function and every
// hand-over through the memory record formats (drivers/orb/orb_records.h) and the engine's conversions:
// orb_level's corner words, orb_patch's int64 Harris records and 48-byte describe records.
OrbFeatures ExtractThroughHelpers(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options) {
  const std::vector<cv::Mat> pyramid = BuildOrbPyramid(gray, options);
  const std::vector<cv::Mat> masks = BuildOrbMaskPyramid(mask, options);
  const std::vector<int> budgets = OrbLevelBudgets(options);
  std::vector<OrbLevelOutput> levels(pyramid.size());
  for (size_t k = 0; k < pyramid.size(); ++k) {
    const cv::Mat& level = pyramid[k];
    // orb_level: edge-filtered corners, no mask.
    const std::vector<FastCorner> found = DetectOrbLevelCorners(level, cv::Mat(), options);
    const std::vector<uint32_t> words = drivers::PackOrbCorners(orb_frame::ToRecords(found));
    const std::vector<FastCorner> corners =
        orb_frame::ToFastCorners(drivers::UnpackOrbCorners(words.data(), words.size()));
    const std::vector<FastCorner> candidates =
        SelectOrbCandidates(corners, masks.empty() ? cv::Mat() : masks[k], budgets[k]);
    // orb_patch mode 0.
    std::vector<int64_t> harris;
    for (const FastCorner& c : candidates) {
      uint8_t bytes[drivers::kOrbHarrisRecordBytes];
      drivers::PackOrbHarrisRecord(HarrisScore(level, c.x, c.y), bytes);
      harris.push_back(drivers::UnpackOrbHarrisRecord(bytes));
    }
    levels[k].keypoints = SelectOrbByHarris(static_cast<int>(k), candidates, harris, budgets[k]);
    // orb_patch mode 1.
    if (levels[k].keypoints.empty()) continue;
    const cv::Mat blurred = GaussianBlur7(level);
    std::vector<drivers::OrbDescribeRecord> records;
    for (const OrbKeypoint& kp : levels[k].keypoints) {
      drivers::OrbDescribeRecord r;
      const OrbMoments m = IntensityMoments(level, kp.x, kp.y);
      r.m10 = m.m10;
      r.m01 = m.m01;
      r.angle_bin = static_cast<uint8_t>(QuantizeOrbAngle(m.m10, m.m01));
      ComputeSteeredBrief(blurred, kp.x, kp.y, r.angle_bin, r.descriptor);
      uint8_t bytes[drivers::kOrbDescribeRecordBytes];
      drivers::PackOrbDescribeRecord(r, bytes);
      records.push_back(drivers::UnpackOrbDescribeRecord(bytes));
    }
    levels[k].described = orb_frame::ToDescribed(records, [](size_t i) { return "record " + std::to_string(i); });
  }
  return AssembleOrbFeatures(levels);
}

void ExpectSameFeatures(const OrbFeatures& a, const OrbFeatures& b, const std::string& what) {
  ASSERT_EQ(a.keypoints.size(), b.keypoints.size()) << what;
  for (size_t i = 0; i < a.keypoints.size(); ++i) ASSERT_EQ(a.keypoints[i], b.keypoints[i]) << what << " #" << i;
  ASSERT_EQ(a.descriptors.rows, b.descriptors.rows) << what;
  ASSERT_EQ(a.descriptors.cols, 32) << what;
  EXPECT_EQ(cv::norm(a.descriptors, b.descriptors, cv::NORM_HAMMING), 0) << what;
}

TEST(OrbSelectTest, TwoStepSelectionEqualsSelectOrbLevelKeypoints) {
  const auto images = Subset();
  COVIS_REQUIRE_DATA(images);
  for (int nfeatures : {500, 1000}) {
    OrbOptions options;
    options.nfeatures = nfeatures;
    const std::vector<int> budgets = OrbLevelBudgets(options);
    for (const auto& image : images) {
      const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
      const auto pyramid = BuildOrbPyramid(gray, options);
      for (int k = 0; k < options.nlevels; ++k) {
        const auto corners = DetectOrbLevelCorners(pyramid[k], cv::Mat(), options);
        const auto golden = SelectOrbLevelKeypoints(pyramid[k], k, corners, budgets[k]);
        const auto candidates = SelectOrbCandidates(corners, cv::Mat(), budgets[k]);
        EXPECT_LE(candidates.size(), corners.size());
        std::vector<int64_t> harris;
        for (const FastCorner& c : candidates) harris.push_back(HarrisScore(pyramid[k], c.x, c.y));
        const auto ours = SelectOrbByHarris(k, candidates, harris, budgets[k]);
        ASSERT_EQ(ours, golden) << image.name << " n=" << nfeatures << " level " << k;
      }
    }
  }
}

TEST(OrbSelectTest, AcceleratedCompositionEqualsGoldenOnRealImages) {
  const auto images = Subset();
  COVIS_REQUIRE_DATA(images);
  for (int nfeatures : {500, 1000}) {
    OrbOptions options;
    options.nfeatures = nfeatures;
    for (const auto& image : images) {
      const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
      ExpectSameFeatures(ExtractThroughHelpers(gray, cv::Mat(), options), ExtractOrbGolden(gray, cv::Mat(), options),
                         image.name + " n=" + std::to_string(nfeatures));
    }
  }
}

// With a mask the ARM applies it (orb_level does not know about masks); the golden applies it during detection.
TEST(OrbSelectTest, MaskAppliedOnTheArmEqualsGolden) {
  const auto images = Subset();
  COVIS_REQUIRE_DATA(images);
  const cv::Mat gray = test::LoadGrayOrEmpty(images.front().path);
  cv::Mat mask(gray.size(), CV_8UC1, cv::Scalar(0));
  cv::circle(mask, {gray.cols / 2, gray.rows / 2}, gray.rows / 3, cv::Scalar(255), cv::FILLED);
  mask(cv::Rect(0, 0, gray.cols / 4, gray.rows / 4)).setTo(7);  // any non-zero value counts at level 0
  OrbOptions options;
  options.nfeatures = 1000;
  const OrbFeatures golden = ExtractOrbGolden(gray, mask, options);
  ExpectSameFeatures(ExtractThroughHelpers(gray, mask, options), golden, images.front().name + " masked");
  // The mask did act: the keypoints differ from the unmasked ones and all lie where their level mask is set.
  EXPECT_NE(golden.keypoints, ExtractOrbGolden(gray, cv::Mat(), options).keypoints);
  const auto masks = BuildOrbMaskPyramid(mask, options);
  for (const OrbKeypoint& kp : golden.keypoints) EXPECT_NE(masks[kp.level].at<uint8_t>(kp.y, kp.x), 0);
}

// Ties at both cuts keep more than the budget, and the order stays raster order.
TEST(OrbSelectTest, TiesAtTheCutsKeepMoreInRasterOrder) {
  std::vector<FastCorner> corners;
  for (int i = 0; i < 10; ++i) corners.push_back({40 + i, 40, static_cast<uint8_t>(i < 5 ? 30 : 20)});
  corners[7].score = 50;
  // budget 2 -> best 4 by score: 50 and the five 30s tie at the 4th place -> 6 kept.
  const auto candidates = SelectOrbCandidates(corners, cv::Mat(), 2);
  ASSERT_EQ(candidates.size(), 6u);
  for (size_t i = 1; i < candidates.size(); ++i) EXPECT_LT(candidates[i - 1].x, candidates[i].x);
  EXPECT_EQ(candidates.back().x, 47);
  const std::vector<int64_t> harris = {5, 9, 9, 1, 9, 3};
  const auto kps = SelectOrbByHarris(3, candidates, harris, 2);
  ASSERT_EQ(kps.size(), 3u);  // three 9s tie at the 2nd place
  EXPECT_EQ(kps[0].x, 41);
  EXPECT_EQ(kps[1].x, 42);
  EXPECT_EQ(kps[2].x, 44);
  EXPECT_EQ(kps[0].level, 3);
  EXPECT_EQ(kps[0].harris, 9);
  EXPECT_EQ(kps[0].fast_score, 30);
}

TEST(OrbSelectTest, BadInputIsRejected) {
  const std::vector<FastCorner> corners = {{50, 60, 30}};
  EXPECT_THROW(SelectOrbCandidates(corners, cv::Mat(40, 40, CV_8UC1, cv::Scalar(255)), 5), InputError);
  EXPECT_THROW(SelectOrbCandidates(corners, cv::Mat(100, 100, CV_16UC1), 5), InputError);
  EXPECT_THROW(SelectOrbByHarris(0, corners, {}, 5), InputError);
  std::vector<OrbLevelOutput> levels(2);
  levels[1].keypoints.push_back(OrbKeypoint{});  // level 0 keypoint in entry 1
  levels[1].described.emplace_back();
  EXPECT_THROW(AssembleOrbFeatures(levels), InputError);
  levels[1].keypoints[0].level = 1;
  levels[1].described.clear();
  EXPECT_THROW(AssembleOrbFeatures(levels), InputError);
  levels[1].described.emplace_back();
  EXPECT_EQ(AssembleOrbFeatures(levels).descriptors.rows, 1);
}

}  // namespace
}  // namespace covis
