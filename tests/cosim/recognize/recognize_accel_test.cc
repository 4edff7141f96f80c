// The accelerated path of correspondence grouping: the correspondence search through covis::Matcher's "sim" backend
// (the matcher driver on the PL twin, registered by drivers/match) must return exactly what covis::Matcher's exact
// software search returns on the same quantised SHOT352, and the milk carton must be found through it. Fabric time
// is the twin's cycle count at 150 MHz as the Matcher reports it (simulated, printed for the record).
#include <cmath>
#include <iostream>
#include <map>
#include <optional>

#include <gtest/gtest.h>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/recognize/recognizer.h"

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
  EXPECT_EQ(CreateCorrespondenceSearch("accel")->Name(), "accel:sim");
  EXPECT_EQ(CreateCorrespondenceSearch("accel:board")->Name(), "accel:board");
  EXPECT_THROW(CreateCorrespondenceSearch("accel:gpu"), InputError);
}

// Records what the pipeline asked the twin and what it answered, so one (slow) twin run serves both checks.
class RecordingSearch final : public CorrespondenceSearch {
 public:
  explicit RecordingSearch(std::unique_ptr<CorrespondenceSearch> inner) : inner_(std::move(inner)) {}
  std::string Name() const override { return inner_->Name(); }
  std::vector<DescriptorMatch> Nearest(const cv::Mat& model, const cv::Mat& scene) override {
    model_ = model.clone();
    scene_ = scene.clone();
    matches_ = inner_->Nearest(model, scene);
    return matches_;
  }
  std::optional<double> LastFabricMs() const override { return inner_->LastFabricMs(); }
  std::optional<double> FabricClockMhz() const override { return inner_->FabricClockMhz(); }
  std::optional<AccelRunStats> LastRun() const override { return inner_->LastRun(); }
  cv::Mat model_, scene_;
  std::vector<DescriptorMatch> matches_;

 private:
  std::unique_ptr<CorrespondenceSearch> inner_;
};

// The milk carton through the accelerated search; the twin's answers equal covis::Matcher's exact software search on
// the same descriptors row for row (nearest model row and distance).
TEST(RecognizeAccel, MilkFoundThroughTheTwinWhichEqualsExactSearch) {
  const auto d = Load();
  if (!d) GTEST_SKIP() << "real data not found under " << DataDir();
  RecordingSearch twin(CreateCorrespondenceSearch("accel"));
  const RecognitionResult r = Recognize(d->model, d->scene, RecognizerOptions::Tutorial(), &twin);
  std::cout << "accel: " << r.model_keypoints << " / " << r.scene_keypoints << " keypoints, " << r.correspondences
            << " correspondences, " << r.instances.size() << " instance(s)";
  for (const auto& in : r.instances)
    std::cout << " [" << in.correspondences << " corr, rot " << RotationAngle(in.R) * 57.29577951308232 << " deg, trans "
              << in.t.norm() * 1e3 << " mm, rms " << in.rms << "]";
  std::cout << "; search fabric " << r.times.search_fabric_ms.value_or(-1) << " ms (simulated @"
            << r.times.fabric_clock_mhz.value_or(0) << " MHz), host " << r.times.search << " ms\n";
  EXPECT_EQ(r.search_backend, "accel:sim");
  ASSERT_TRUE(twin.LastRun().has_value());
  EXPECT_EQ(twin.LastRun()->backend, "sim");
  EXPECT_GT(twin.LastRun()->fabric_cycles, 0u);
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_LT(RotationAngle(r.instances[0].R) * 57.29577951308232, 2.0);
  EXPECT_LT(r.instances[0].t.norm(), 0.005);
  ASSERT_TRUE(r.times.search_fabric_ms.has_value());
  EXPECT_GT(*r.times.search_fabric_ms, 0);
  EXPECT_EQ(*r.times.fabric_clock_mhz, 150.0);

  ASSERT_GT(twin.scene_.rows, 3000);
  const auto e = CreateCorrespondenceSearch("exact")->Nearest(twin.model_, twin.scene_);
  const auto& a = twin.matches_;
  ASSERT_EQ(a.size(), e.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].scene_row, e[i].scene_row) << i;
    ASSERT_EQ(a[i].model_row, e[i].model_row) << "scene row " << e[i].scene_row;
    ASSERT_EQ(a[i].squared_distance, e[i].squared_distance) << "scene row " << e[i].scene_row;
  }
  // Against PCL's float kd-tree search: the u8 quantisation may change the nearest neighbour of a few rows.
  const auto f = CreateFlannSearch()->Nearest(twin.model_, twin.scene_);
  ASSERT_EQ(f.size(), e.size());
  int same = 0;
  for (std::size_t i = 0; i < f.size(); ++i) same += f[i].model_row == e[i].model_row;
  std::cout << twin.model_.rows << " x " << twin.scene_.rows << " SHOT352: twin == exact on all rows; nearest model row "
            << "equal to FLANN's on " << same << " / " << f.size() << "\n";
  EXPECT_GE(same, static_cast<int>(f.size() * 95 / 100));
}

}  // namespace
}  // namespace covis
