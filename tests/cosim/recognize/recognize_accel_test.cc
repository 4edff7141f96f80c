// The accelerated path of correspondence grouping: the correspondence search on the match_accel twin must return
// exactly what covis::Matcher's exact software search returns on the same quantised SHOT352, and the milk carton must
// be found through it. Fabric time is the twin's cycle count at 150 MHz (simulated, printed for the record).
#include <cmath>
#include <iostream>
#include <map>
#include <optional>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/recognize/recognizer.h"
#include "sw/recognize/twin_search.h"

namespace covis {
namespace {

struct Data {
  Cloud model, scene;
};

std::optional<Data> Load() {
  const auto m = FindDataFile("pcl/milk.pcd"), s = FindDataFile("pcl/milk_cartoon_all_small_clorox.pcd");
  if (!m || !s) return std::nullopt;
  return Data{LoadCloud(*m), LoadCloud(*s)};
}

TEST(RecognizeAccel, AccelIsRegisteredInThisBinary) {
  bool found = false;
  for (const auto& b : CorrespondenceSearchBackends()) found = found || b == "accel";
  EXPECT_TRUE(found);
  EXPECT_EQ(CreateCorrespondenceSearch("accel")->Name(), "accel");
}

TEST(RecognizeAccel, TwinSearchEqualsExactSoftwareOnRealShot) {
  const auto d = Load();
  if (!d) GTEST_SKIP() << "real data not found under " << DataDir();
  const cv::Mat model = ComputeShotFeatures(d->model, ShotOptions::TutorialModel()).FiniteDescriptors();
  const cv::Mat scene = ComputeShotFeatures(d->scene, ShotOptions::TutorialScene()).FiniteDescriptors();
  auto exact = CreateCorrespondenceSearch("exact");
  auto twin = CreateTwinSearch(150e6);
  const auto e = exact->Nearest(model, scene);
  const auto a = twin->Nearest(model, scene);
  ASSERT_EQ(a.size(), e.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].scene_row, e[i].scene_row) << i;
    ASSERT_EQ(a[i].model_row, e[i].model_row) << "scene row " << e[i].scene_row;
    ASSERT_EQ(a[i].squared_distance, e[i].squared_distance) << "scene row " << e[i].scene_row;
  }
  ASSERT_TRUE(twin->LastFabricMs().has_value());
  EXPECT_GT(*twin->LastFabricMs(), 0);
  // Against PCL's float kd-tree search: the u8 quantisation may change the nearest neighbour of a few rows.
  const auto f = CreateFlannSearch()->Nearest(model, scene);
  ASSERT_EQ(f.size(), e.size());
  int same = 0;
  for (std::size_t i = 0; i < f.size(); ++i) same += f[i].model_row == e[i].model_row;
  std::cout << model.rows << " x " << scene.rows << " SHOT352: twin == exact on all rows; nearest model row equal to "
            << "FLANN's on " << same << " / " << f.size() << "; fabric time " << *twin->LastFabricMs()
            << " ms (simulated @150 MHz)\n";
  EXPECT_GE(same, static_cast<int>(f.size() * 95 / 100));
}

TEST(RecognizeAccel, MilkFoundThroughTheAcceleratedSearch) {
  const auto d = Load();
  if (!d) GTEST_SKIP() << "real data not found under " << DataDir();
  RecognizerOptions o = RecognizerOptions::Tutorial();
  o.search = "accel";
  const RecognitionResult r = Recognize(d->model, d->scene, o);
  std::cout << "accel: " << r.model_keypoints << " / " << r.scene_keypoints << " keypoints, " << r.correspondences
            << " correspondences, " << r.instances.size() << " instance(s)";
  for (const auto& in : r.instances)
    std::cout << " [" << in.correspondences << " corr, rot " << RotationAngle(in.R) * 57.29577951308232 << " deg, trans "
              << in.t.norm() * 1e3 << " mm, rms " << in.rms << "]";
  std::cout << "; search fabric " << r.times.search_fabric_ms.value_or(-1) << " ms (simulated @"
            << r.times.fabric_clock_mhz.value_or(0) << " MHz), host " << r.times.search << " ms\n";
  EXPECT_EQ(r.search_backend, "accel");
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_LT(RotationAngle(r.instances[0].R) * 57.29577951308232, 2.0);
  EXPECT_LT(r.instances[0].t.norm(), 0.005);
  ASSERT_TRUE(r.times.search_fabric_ms.has_value());
  EXPECT_EQ(*r.times.fabric_clock_mhz, 150.0);
}

}  // namespace
}  // namespace covis
