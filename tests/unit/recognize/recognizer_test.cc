#include "sw/recognize/recognizer.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <random>
#include <string>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"

namespace covis {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

struct RealClouds {
  Cloud model, scene;
};

std::optional<RealClouds> LoadMilkInClorox() {
  const auto model = FindDataFile("pcl/milk.pcd");
  const auto scene = FindDataFile("pcl/milk_cartoon_all_small_clorox.pcd");
  if (!model || !scene) return std::nullopt;
  return RealClouds{LoadCloud(*model), LoadCloud(*scene)};
}

#define REQUIRE_MILK(clouds)                                                                    \
  const auto clouds = LoadMilkInClorox();                                                     \
  if (!clouds) GTEST_SKIP() << "pcl/milk.pcd or the clorox scene not found under " << DataDir()

// PCL's float kd-tree search barely prunes in 352 dimensions; the runs with PCL's unit-test parameters (7756 scene
// keypoints) use covis::Matcher's exact search when this build has it, to keep the suite fast.
std::string FastSearch() {
  for (const auto& b : CorrespondenceSearchBackends())
    if (b == "exact") return b;
  return "flann";
}

void Print(const char* what, const RecognitionResult& r) {
  std::cout << what << ": keypoints " << r.model_keypoints << " / " << r.scene_keypoints << ", correspondences "
            << r.correspondences << ", instances " << r.instances.size();
  for (const auto& i : r.instances)
    std::cout << " [" << i.correspondences << " corr, rot " << RotationAngle(i.R) * kDeg << " deg, trans "
              << i.t.norm() * 1000 << " mm, rms " << i.rms << ", keypoint rms " << i.keypoint_rms << "]";
  std::cout << ", host ms: scene normals " << r.times.scene_normals << ", scene SHOT " << r.times.scene_descriptors
            << ", search " << r.times.search << ", total " << r.times.total << "\n";
}

TEST(Recognizer, OptionsCheckRejectsBadValues) {
  EXPECT_NO_THROW(RecognizerOptions::Tutorial().Check());
  EXPECT_NO_THROW(RecognizerOptions::PclUnitTest(Grouping::kGeometricConsistency).Check());
  RecognizerOptions o;
  o.cg_size = 0;
  EXPECT_THROW(o.Check(), InputError);
  o = RecognizerOptions{};
  o.rf_radius = std::nan("");
  EXPECT_THROW(o.Check(), InputError);
  o = RecognizerOptions{};
  o.model.sampling_radius = -1;
  EXPECT_THROW(o.Check(), InputError);
  o = RecognizerOptions{};
  o.icp = true;
  o.icp_max_iterations = 0;
  EXPECT_THROW(o.Check(), InputError);
  o = RecognizerOptions{};
  o.search = "no-such-backend";
  EXPECT_THROW(Recognize(MakeCloud({{0, 0, 0}}, "a"), MakeCloud({{0, 0, 0}}, "b"), o), InputError);
}

TEST(Recognizer, EmptyCloudsAreInputErrors) {
  const Cloud one = MakeCloud({{0, 0, 0}, {0.01f, 0, 0}, {0, 0.01f, 0}}, "tiny");
  EXPECT_THROW(Recognize(Cloud{}, one, RecognizerOptions{}), InputError);
  EXPECT_THROW(Recognize(one, Cloud{}, RecognizerOptions{}), InputError);
}

TEST(Recognizer, RotationAngle) {
  EXPECT_NEAR(RotationAngle(Eigen::Matrix3d::Identity()), 0, 1e-12);
  EXPECT_NEAR(RotationAngle(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix()), 0.3, 1e-9);
}

// The tutorial's run (PCL docs: 732 / 3747 keypoints, 1768 correspondences, 1 instance of 24 correspondences with
// PCL 1.8 and the organised-neighbour normals; the anchors file measured 739 / 3741 / 1823 / 37 with PCL 1.13).
TEST(Recognizer, MilkInCloroxTutorialFindsOneInstanceAtIdentity) {
  REQUIRE_MILK(clouds);
  const RecognitionResult r = Recognize(clouds->model, clouds->scene, RecognizerOptions::Tutorial());
  Print("tutorial", r);
  EXPECT_EQ(r.search_backend, "flann");
  EXPECT_GE(r.model_keypoints, 700);
  EXPECT_LE(r.model_keypoints, 760);
  EXPECT_GE(r.scene_keypoints, 3600);
  EXPECT_LE(r.scene_keypoints, 3900);
  EXPECT_GE(r.correspondences, 1500);
  EXPECT_LE(r.correspondences, 2100);
  ASSERT_EQ(r.instances.size(), 1u);
  const auto& inst = r.instances[0];
  EXPECT_GE(inst.correspondences, 10);
  EXPECT_LT(RotationAngle(inst.R) * kDeg, 2.0);
  EXPECT_LT(inst.t.norm(), 0.005);
  EXPECT_LT(inst.rms, 1e-2);
  EXPECT_GT(r.times.total, 0);
  EXPECT_FALSE(r.times.search_fabric_ms.has_value());
}

TEST(Recognizer, MilkInCloroxPclUnitTestHoughRmsBelow1em2) {
  REQUIRE_MILK(clouds);
  RecognizerOptions o = RecognizerOptions::PclUnitTest(Grouping::kHough);
  o.search = FastSearch();
  const RecognitionResult r = Recognize(clouds->model, clouds->scene, o);
  Print("pcl unit test, hough", r);
  ASSERT_GE(r.instances.size(), 1u);
  EXPECT_LT(r.instances[0].rms, 1e-2);
}

TEST(Recognizer, MilkInCloroxPclUnitTestGcOneInstanceRmsBelow1em4AndIcpKeepsIt) {
  REQUIRE_MILK(clouds);
  RecognizerOptions o = RecognizerOptions::PclUnitTest(Grouping::kGeometricConsistency);
  o.search = FastSearch();
  o.icp = true;
  const RecognitionResult r = Recognize(clouds->model, clouds->scene, o);
  Print("pcl unit test, gc + icp", r);
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_LT(r.instances[0].rms, 1e-4);
  EXPECT_TRUE(r.instances[0].icp_refined);
  EXPECT_EQ(r.times.reference_frames, 0);  // GC needs no reference frames
}

// The model cut out of the scene (every scene point within 2 cm of the model removed): no instance, not a false pose.
TEST(Recognizer, SceneWithoutTheModelGivesNoInstance) {
  REQUIRE_MILK(clouds);
  const Cloud scene = RemovePointsNear(clouds->scene, clouds->model, 0.02);
  ASSERT_LT(scene.size(), clouds->scene.size() - clouds->model.size() / 2);
  const RecognitionResult r = Recognize(clouds->model, scene, RecognizerOptions::Tutorial());
  Print("model removed", r);
  EXPECT_GT(r.correspondences, 0);  // the search still runs and finds (wrong) matches ...
  EXPECT_EQ(r.instances.size(), 0u);  // ... that do not vote for one pose
}

}  // namespace
}  // namespace covis
