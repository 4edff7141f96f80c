// Correspondence grouping on the real PCL data (milk.pcd in the clorox scene, tutorial parameters): the whole
// pipeline per search backend and thread count, with every stage's host CPU time as a counter, and the search
// alone per backend on the tutorial's SHOT352 descriptors.
#include <benchmark/benchmark.h>

#include <memory>
#include <optional>

#include "sw/core/data_dir.h"
#include "sw/recognize/recognizer.h"

namespace covis {
namespace {

struct Data {
  Cloud model, scene;
  cv::Mat model_desc, scene_desc;
};

const Data* GetData() {
  static const std::optional<Data> data = []() -> std::optional<Data> {
    const auto m = FindDataFile("pcl/milk.pcd"), s = FindDataFile("pcl/milk_cartoon_all_small_clorox.pcd");
    if (!m || !s) return std::nullopt;
    Data d{LoadCloud(*m), LoadCloud(*s), {}, {}};
    d.model_desc = ComputeShotFeatures(d.model, ShotOptions::TutorialModel()).FiniteDescriptors();
    d.scene_desc = ComputeShotFeatures(d.scene, ShotOptions::TutorialScene()).FiniteDescriptors();
    return d;
  }();
  return data ? &*data : nullptr;
}

const char* kBackends[] = {"flann", "exact"};

void BM_Recognize(benchmark::State& state) {
  const Data* d = GetData();
  if (!d) return state.SkipWithError("real data not found under COVIS_DATA_DIR");
  RecognizerOptions o;
  o.search = kBackends[state.range(0)];
  o.model.threads = o.scene.threads = static_cast<int>(state.range(1));
  StageTimes sum;
  int n = 0, instances = 0, correspondences = 0;
  for (auto _ : state) {
    const RecognitionResult r = Recognize(d->model, d->scene, o);
    const StageTimes& t = r.times;
    sum.model_normals += t.model_normals, sum.scene_normals += t.scene_normals;
    sum.model_sampling += t.model_sampling, sum.scene_sampling += t.scene_sampling;
    sum.model_descriptors += t.model_descriptors, sum.scene_descriptors += t.scene_descriptors;
    sum.search += t.search, sum.reference_frames += t.reference_frames, sum.grouping += t.grouping;
    instances = static_cast<int>(r.instances.size());
    correspondences = r.correspondences;
    ++n;
  }
  state.SetLabel(std::string(o.search) + ", threads " + std::to_string(o.model.threads));
  auto avg = [&](double v) { return benchmark::Counter(v / std::max(1, n)); };
  state.counters["model_normals_ms"] = avg(sum.model_normals);
  state.counters["scene_normals_ms"] = avg(sum.scene_normals);
  state.counters["model_sampling_ms"] = avg(sum.model_sampling);
  state.counters["scene_sampling_ms"] = avg(sum.scene_sampling);
  state.counters["model_shot_ms"] = avg(sum.model_descriptors);
  state.counters["scene_shot_ms"] = avg(sum.scene_descriptors);
  state.counters["search_ms"] = avg(sum.search);
  state.counters["rf_ms"] = avg(sum.reference_frames);
  state.counters["hough_ms"] = avg(sum.grouping);
  state.counters["correspondences"] = correspondences;
  state.counters["instances"] = instances;
}
// (backend, threads): both backends single-threaded, then FLANN with both cores.
BENCHMARK(BM_Recognize)->Args({0, 1})->Args({1, 1})->Args({0, 2})->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_Search(benchmark::State& state) {
  const Data* d = GetData();
  if (!d) return state.SkipWithError("real data not found under COVIS_DATA_DIR");
  std::unique_ptr<CorrespondenceSearch> search;
  try {
    search = CreateCorrespondenceSearch(kBackends[state.range(0)]);
  } catch (const std::exception& e) {
    return state.SkipWithError(e.what());
  }
  std::size_t matches = 0;
  for (auto _ : state) {
    const auto m = search->Nearest(d->model_desc, d->scene_desc);
    matches = m.size();
    benchmark::DoNotOptimize(m.data());
  }
  state.SetLabel(search->Name() + ": " + std::to_string(d->scene_desc.rows) + " queries x " +
                 std::to_string(d->model_desc.rows) + " model SHOT352");
  state.counters["matches"] = static_cast<double>(matches);
}
BENCHMARK(BM_Search)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->MinTime(1.0);

}  // namespace
}  // namespace covis

BENCHMARK_MAIN();
