#include "sw/sfm/visual_odometry.h"

#include <unistd.h>

#include <cstdio>
#include <memory>
#include <tuple>

#include <gtest/gtest.h>

#include "sw/core/error.h"
#include "sw/eval/metrics.h"
#include "sw/sfm/run.h"
#include "sw/synth/synth_sequence.h"

namespace covis::sfm {
namespace {
namespace fs = std::filesystem;

// One synthetic sequence shared by the tests of this file (rendering is the slow part).
const fs::path& SyntheticSequence() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("covis_vo_synth_" + std::to_string(::getpid()));
    fs::remove_all(d);
    synth::SynthOptions o;
    o.frames = 60;
    o.seed = 3;
    synth::WriteSynthSequence(d, o);
    return d;
  }();
  return dir;
}

// The first 30 frames of the synthetic sequence through a VisualOdometry with `options`; also the tracked count.
struct SyntheticRun {
  std::unique_ptr<VisualOdometry> vo;
  int tracked = 0;
};
SyntheticRun RunFirstFrames(const VisualOdometryOptions& options) {
  SyntheticRun run{std::make_unique<VisualOdometry>(ReadCalibration(SyntheticSequence() / "calibration.yaml"), options)};
  auto seq = OpenSequence(SyntheticSequence().string(), 30);
  while (auto f = seq->Next()) run.tracked += run.vo->Process(*f) == FrameStatus::kTracked;
  return run;
}

TEST(VisualOdometry, RecoversTheSyntheticTrajectory) {
  RunOptions o;
  o.data = SyntheticSequence().string();
  o.out = SyntheticSequence().string() + "_out";
  o.force = true;
  o.colmap = true;
  const RunReport r = RunSfm(o);
  std::printf("%s", FormatReport(r).c_str());  // the synthetic row of docs/benchmarks.md
  EXPECT_FALSE(r.failed);
  EXPECT_EQ(r.lost, 0) << FormatReport(r);
  ASSERT_TRUE(r.ate.has_value());
  EXPECT_EQ(r.ate->pairs, 60);
  // 5 m of path: the Sim(3)-aligned error must be a small fraction of it.
  EXPECT_LT(r.ate->translation.rmse, 0.02 * r.ground_truth_length) << FormatReport(r);
  for (const char* f : {"trajectory.tum", "trajectory.kitti", "map.ply", "stages.csv", "stages.json", "stages.png",
                        "trajectory.png", "colmap/images.txt", "colmap/points3D.txt", "colmap/cameras.txt"}) {
    EXPECT_TRUE(fs::exists(o.out / f)) << f;
  }
  // The written trajectory has one pose per frame with the frame stamps.
  const eval::Trajectory written = eval::ReadTum(o.out / "trajectory.tum");
  ASSERT_EQ(written.size(), 60u);
  EXPECT_NEAR(written[1].stamp, 1.0 / 30, 1e-6);
}

TEST(VisualOdometry, RefusesNonEmptyOutputWithoutForce) {
  RunOptions o;
  o.data = SyntheticSequence().string();
  o.out = SyntheticSequence();  // holds the sequence itself
  EXPECT_THROW(RunSfm(o), InputError);
}

TEST(VisualOdometry, ReportsLossInsteadOfInventingPoses) {
  // Frames of pure noise after a good start: the tracker must say "lost", not output a pose.
  auto seq = OpenSequence(SyntheticSequence().string(), 20);
  VisualOdometry vo(ReadCalibration(SyntheticSequence() / "calibration.yaml"), VisualOdometryOptions{});
  while (auto f = seq->Next()) vo.Process(*f);
  ASSERT_EQ(vo.frames().back().status, FrameStatus::kTracked);
  cv::RNG rng(1);
  for (int i = 0; i < 3; ++i) {
    Frame f;
    f.index = 20 + i;
    f.stamp = f.index / 30.0;
    f.name = "noise";
    f.gray.create(480, 640, CV_8U);
    rng.fill(f.gray, cv::RNG::UNIFORM, 0, 256);
    EXPECT_EQ(vo.Process(f), FrameStatus::kLost);
  }
  bool reported = false;
  for (const auto& e : vo.events()) reported |= e.find("tracking lost") != std::string::npos;
  EXPECT_TRUE(reported);
  Frame wrong;
  wrong.name = "small";
  wrong.gray = cv::Mat(100, 100, CV_8U, cv::Scalar(0));
  EXPECT_THROW(vo.Process(wrong), InputError);
}

TEST(VisualOdometry, ReinitialisesANewSegmentAfterALossOrStopsWhenTold) {
  for (const bool reinit : {true, false}) {
    auto seq = OpenSequence(SyntheticSequence().string());
    VisualOdometryOptions o;
    o.reinitialise = reinit;
    VisualOdometry vo(ReadCalibration(SyntheticSequence() / "calibration.yaml"), o);
    cv::RNG rng(7);
    int index = 0;
    while (auto f = seq->Next()) {
      if (f->index == 20) {
        // A covered lens for longer than max_lost_frames: the map cannot be recovered by relocalisation.
        for (int i = 0; i <= o.max_lost_frames + 1; ++i) {
          Frame noise;
          noise.index = index++;
          noise.stamp = noise.index / 30.0;
          noise.name = "noise";
          noise.gray.create(480, 640, CV_8U);
          rng.fill(noise.gray, cv::RNG::UNIFORM, 0, 256);
          EXPECT_EQ(vo.Process(noise), FrameStatus::kLost);
        }
      }
      f->index = index++;
      vo.Process(*f);
    }
    vo.Finish();
    int tracked_after = 0;
    for (const FrameResult& r : vo.frames()) tracked_after += r.segment == 1 && r.status == FrameStatus::kTracked;
    if (reinit) {
      EXPECT_FALSE(vo.failed());
      EXPECT_EQ(vo.segments(), 2);
      EXPECT_GT(tracked_after, 20) << "frames after the re-initialisation must be tracked again";
      bool reported = false;
      for (const auto& e : vo.events()) reported |= e.find("re-initialised") != std::string::npos;
      EXPECT_TRUE(reported);
    } else {
      EXPECT_TRUE(vo.failed());
      EXPECT_EQ(vo.segments(), 1);
      EXPECT_EQ(vo.frames().back().status, FrameStatus::kLost);
    }
  }
}

TEST(VisualOdometry, GatedSelectionIsExactOrConservative) {
  // Query 0: best overall is outside the gate, the gated best (train 2) is in the list with a gated second -> exact.
  // Query 1: one gated neighbour, the list is full: accepted only if it beats ratio x the k-th distance.
  // Query 2: no gated neighbour in a full list -> undecidable, dropped.
  const std::vector<std::vector<cv::DMatch>> knn = {
      {{0, 1, 5.f}, {0, 2, 10.f}, {0, 3, 30.f}, {0, 4, 40.f}},
      {{1, 5, 10.f}, {1, 1, 20.f}, {1, 6, 50.f}, {1, 7, 60.f}},
      {{2, 1, 10.f}, {2, 6, 20.f}, {2, 7, 30.f}, {2, 8, 40.f}},
  };
  auto gate = [](int q, int t) { return q == 0 ? (t == 2 || t == 3) : q == 1 ? t == 5 : t == 0; };
  GateStats stats;
  const auto m = GatedRatioMatch(knn, 4, 9, gate, 0.8, 64, &stats);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].trainIdx, 2);  // 10 <= 0.8 * 30
  EXPECT_EQ(m[1].trainIdx, 5);  // 10 <= 0.8 * 60 (the second gated row is at least 60 away)
  EXPECT_EQ(stats.undecidable, 1);
  // A tighter ratio makes query 1 undecidable rather than accepted.
  GateStats tight;
  EXPECT_EQ(GatedRatioMatch(knn, 4, 9, gate, 0.1, 64, &tight).size(), 0u);
  EXPECT_EQ(tight.undecidable, 2);
}

// Fusing local map points into each new keyframe extends their tracks: more observations per point than without
// it on the same frames, and no fewer tracked frames.
TEST(VisualOdometry, FusingLocalPointsLengthensTracks) {
  auto run = [](double fuse_radius_px) {
    VisualOdometryOptions o;
    o.fuse_radius_px = fuse_radius_px;
    const SyntheticRun r = RunFirstFrames(o);
    double observations = 0, points = 0;
    for (const MapPoint& p : r.vo->map().points) {
      if (p.bad) continue;
      observations += static_cast<double>(p.observations.size());
      ++points;
    }
    return std::make_pair(r.tracked, observations / std::max(1.0, points));
  };
  const auto [tracked_off, per_point_off] = run(0.0);
  const auto [tracked_on, per_point_on] = run(3.0);
  std::printf("observations per map point: %.3f without fusing, %.3f with\n", per_point_off, per_point_on);
  EXPECT_GE(tracked_on, tracked_off);
  EXPECT_GT(per_point_on, 1.05 * per_point_off);
}

// With culling, a two-view point the next keyframe does not confirm leaves the map: among the points created
// before the last keyframe, (almost) none is left with only its two creating views; without culling many are.
TEST(VisualOdometry, UnconfirmedTwoViewPointsAreCulled) {
  auto run = [](int cull_after) {
    VisualOdometryOptions o;
    o.cull_unconfirmed_after = cull_after;
    const SyntheticRun r = RunFirstFrames(o);
    const int last = static_cast<int>(r.vo->map().keyframes.size()) - 1;
    int old_points = 0, two_view = 0;
    for (const MapPoint& p : r.vo->map().points) {
      if (p.bad || p.observations.size() < 2 || p.observations[1].keyframe >= last - 1 || p.observations[1].keyframe <= 1) continue;
      ++old_points;
      two_view += p.observations.size() == 2;
    }
    return std::make_tuple(r.tracked, old_points, two_view);
  };
  const auto [tracked_off, points_off, two_view_off] = run(0);
  const auto [tracked_on, points_on, two_view_on] = run(1);
  std::printf("points with only their two creating views: %d of %d without culling, %d of %d with\n", two_view_off, points_off,
              two_view_on, points_on);
  EXPECT_EQ(tracked_on, tracked_off);
  EXPECT_GT(two_view_off, points_off / 10);
  // BA may drop a third observation later and leave a confirmed point with two views; that is rare.
  EXPECT_LT(two_view_on, points_on / 50 + 1);
}

TEST(VisualOdometry, OptionsAreChecked) {
  VisualOdometryOptions o;
  o.min_tracked = 2;
  EXPECT_THROW(o.Check(), InputError);
  o = VisualOdometryOptions{};
  o.cull_unconfirmed_after = -1;
  EXPECT_THROW(o.Check(), InputError);
  o = VisualOdometryOptions{};
  o.front_end.ratio = 1.5;
  EXPECT_THROW(o.Check(), InputError);
  EXPECT_THROW(ParseBackend("twin"), InputError);
  EXPECT_EQ(ParseBackend("none"), FrontEndBackend::kOff);
  EXPECT_EQ(ParseBackend("sim"), FrontEndBackend::kSim);
  o = VisualOdometryOptions{};
  o.front_end.knn = 1;  // the ratio test needs a second neighbour
  EXPECT_THROW(o.Check(), InputError);
  o = VisualOdometryOptions{};
  o.gated_ratio = 1.2;
  EXPECT_THROW(o.Check(), InputError);
  o = VisualOdometryOptions{};
  o.fuse_radius_px = -1;
  EXPECT_THROW(o.Check(), InputError);
  o = VisualOdometryOptions{};
  o.two_view.min_rotation_free_flow_px = -0.5;
  EXPECT_THROW(o.Check(), InputError);
}

}  // namespace
}  // namespace covis::sfm
