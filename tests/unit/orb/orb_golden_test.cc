#include "sw/orb/orb_golden.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>

#include "sw/core/error.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/harris_score.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/retain_best.h"
#include "sw/orb/steered_brief.h"
#include "sw/core/data_dir.h"
#include "tests/support/test_data.h"

namespace covis {
namespace {

using Key = std::tuple<int, int, int>;  // level, x, y

std::vector<test::NamedImage> Subset() {
  std::vector<test::NamedImage> out;
  for (const auto& image : test::AllRealImages()) {
    if (image.name == "graf1" || image.name == "graf3" || image.name == "box" || image.name == "box_in_scene" ||
        image.name == "rgbd/1" || image.name == "kitti07/000000" || image.name == "kitti07/000080") {
      out.push_back(image);
    }
  }
  return out;
}

// The golden output is the composition of its phases, in its documented order and bounds.
TEST(OrbGoldenTest, OutputIsTheCompositionOfThePhases) {
  const auto images = Subset();
  COVIS_REQUIRE_DATA(images);
  OrbOptions options;
  options.nfeatures = 1000;
  for (const auto& image : images) {
    const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
    const OrbFeatures features = ExtractOrbGolden(gray, cv::Mat(), options);
    ASSERT_EQ(features.descriptors.rows, static_cast<int>(features.keypoints.size()));
    ASSERT_EQ(features.descriptors.cols, 32);
    const auto pyramid = BuildOrbPyramid(gray, options);
    const auto budgets = OrbLevelBudgets(options);
    size_t next = 0;
    for (int level = 0; level < options.nlevels; ++level) {
      const auto corners = DetectOrbLevelCorners(pyramid[level], cv::Mat(), options);
      std::vector<OrbKeypoint> kps = SelectOrbLevelKeypoints(pyramid[level], level, corners, budgets[level]);
      OrientOrbKeypoints(pyramid[level], &kps);
      const cv::Mat blurred = GaussianBlur7(pyramid[level]);
      for (const OrbKeypoint& kp : kps) {
        ASSERT_LT(next, features.keypoints.size());
        ASSERT_EQ(features.keypoints[next], kp) << image.name << " level " << level;
        EXPECT_GE(kp.x, 31);
        EXPECT_LT(kp.x, pyramid[level].cols - 31);
        EXPECT_EQ(kp.harris, HarrisScore(pyramid[level], kp.x, kp.y));
        uint8_t desc[32];
        ComputeSteeredBrief(blurred, kp.x, kp.y, kp.angle_bin, desc);
        ASSERT_EQ(0, std::memcmp(desc, features.descriptors.ptr<uint8_t>(static_cast<int>(next)), 32));
        ++next;
      }
      // Budget: exactly the budget unless there are fewer corners or ties at the Harris cut.
      if (static_cast<int>(kps.size()) != budgets[level]) {
        EXPECT_TRUE(static_cast<int>(corners.size()) < budgets[level] || static_cast<int>(kps.size()) > budgets[level])
            << image.name << " level " << level;
      }
    }
    EXPECT_EQ(next, features.keypoints.size());
    // Determinism.
    const OrbFeatures again = ExtractOrbGolden(gray, cv::Mat(), options);
    EXPECT_EQ(again.keypoints, features.keypoints);
    EXPECT_EQ(cv::norm(again.descriptors, features.descriptors, cv::NORM_HAMMING), 0);
  }
}

// Against cv::ORB itself: the same keypoints (positions per level) up to float-vs-integer Harris ties, and
// descriptors that differ only by the angle bins and the +-1 blur differences.
TEST(OrbGoldenTest, AgreesWithCvOrbOnRealImages) {
  const auto images = Subset();
  COVIS_REQUIRE_DATA(images);
  for (int nfeatures : {500, 1000}) {
    OrbOptions options;
    options.nfeatures = nfeatures;
    for (const auto& image : images) {
      const cv::Mat gray = test::LoadGrayOrEmpty(image.path);
      const OrbFeatures ours = ExtractOrbGolden(gray, cv::Mat(), options);
      auto cv_orb = cv::ORB::create(nfeatures);
      std::vector<cv::KeyPoint> theirs;
      cv::Mat theirs_desc;
      cv_orb->detectAndCompute(gray, cv::noArray(), theirs, theirs_desc);
      std::map<Key, int> their_index;
      for (size_t i = 0; i < theirs.size(); ++i) {
        const float scale = OrbLevelScale(options, theirs[i].octave);
        their_index[{theirs[i].octave, cvRound(theirs[i].pt.x / scale), cvRound(theirs[i].pt.y / scale)}] =
            static_cast<int>(i);
      }
      int common = 0;
      double bits = 0;
      for (size_t i = 0; i < ours.keypoints.size(); ++i) {
        const OrbKeypoint& kp = ours.keypoints[i];
        auto it = their_index.find({kp.level, kp.x, kp.y});
        if (it == their_index.end()) continue;
        ++common;
        bits += cv::norm(ours.descriptors.row(static_cast<int>(i)), theirs_desc.row(it->second), cv::NORM_HAMMING);
      }
      const double overlap = static_cast<double>(common) / std::max(ours.keypoints.size(), theirs.size());
      const double mean_bits = bits / std::max(common, 1);
      std::cout << "[ info ] " << image.name << " n=" << nfeatures << ": ours " << ours.keypoints.size()
                << ", cv::ORB " << theirs.size() << ", common " << common << " (" << 100 * overlap
                << " %), mean Hamming at common keypoints " << mean_bits << " bits\n";
      EXPECT_GE(overlap, 0.97) << image.name;
      EXPECT_LE(mean_bits, 20.0) << image.name;  // measured 7.7-10.5 with 64 angle bins (13-17.5 with 32)
    }
  }
}

TEST(OrbGoldenTest, MaskRestrictsKeypoints) {
  const auto images = Subset();
  COVIS_REQUIRE_DATA(images);
  const cv::Mat gray = test::LoadGrayOrEmpty(images[0].path);
  cv::Mat mask(gray.size(), CV_8UC1, cv::Scalar(0));
  const cv::Rect inside(gray.cols / 4, gray.rows / 4, gray.cols / 2, gray.rows / 2);
  mask(inside).setTo(255);
  const OrbFeatures f = ExtractOrbGolden(gray, mask, OrbOptions{});
  ASSERT_FALSE(f.keypoints.empty());
  for (const OrbKeypoint& kp : f.keypoints) {
    const float s = OrbLevelScale(OrbOptions{}, kp.level);
    EXPECT_TRUE(inside.contains(cv::Point(cvRound(kp.x * s), cvRound(kp.y * s))) ||
                (cv::Rect(inside.x - 2, inside.y - 2, inside.width + 4, inside.height + 4))
                    .contains(cv::Point(cvRound(kp.x * s), cvRound(kp.y * s))))
        << kp.level << " " << kp.x << "," << kp.y;
  }
  EXPECT_THROW(ExtractOrbGolden(gray, cv::Mat(10, 10, CV_8UC1, cv::Scalar(255)), OrbOptions{}), InputError);
}

TEST(OrbGoldenTest, SmallAndFlatImages) {
  const cv::Mat flat(200, 200, CV_8UC1, cv::Scalar(90));
  const OrbFeatures f = ExtractOrbGolden(flat, cv::Mat(), OrbOptions{});
  EXPECT_TRUE(f.keypoints.empty());
  EXPECT_EQ(f.descriptors.rows, 0);
  cv::Mat tiny(40, 40, CV_8UC1);
  cv::randu(tiny, 0, 256);
  EXPECT_NO_THROW(ExtractOrbGolden(tiny, cv::Mat(), OrbOptions{}));  // levels smaller than 2*edge: no keypoints
  EXPECT_THROW(ExtractOrbGolden(cv::Mat(), cv::Mat(), OrbOptions{}), InputError);
}

TEST(OrbGoldenTest, DescribeDropsKeypointsOutsideTheirLevel) {
  cv::Mat noise(300, 300, CV_8UC1);
  cv::randu(noise, 0, 256);
  std::vector<OrbKeypoint> given(3);
  given[0].level = 0, given[0].x = 150, given[0].y = 150, given[0].angle_bin = 5;
  given[1].level = 2, given[1].x = 5, given[1].y = 100;  // too close to the left border
  given[2].level = 7, given[2].x = 40, given[2].y = 40, given[2].angle_bin = 31;
  const OrbFeatures f = DescribeOrbGolden(noise, given, OrbOptions{});
  ASSERT_EQ(f.keypoints.size(), 2u);
  EXPECT_EQ(f.keypoints[0], given[0]);
  EXPECT_EQ(f.keypoints[1], given[2]);
  uint8_t desc[32];
  ComputeSteeredBrief(GaussianBlur7(noise), 150, 150, 5, desc);
  EXPECT_EQ(0, std::memcmp(desc, f.descriptors.ptr(0), 32));
  given[0].level = 8;
  EXPECT_THROW(DescribeOrbGolden(noise, given, OrbOptions{}), InputError);
}

}  // namespace
}  // namespace covis
