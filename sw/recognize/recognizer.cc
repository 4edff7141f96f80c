// Correspondence grouping on PCL (PCL tutorial "3D Object Recognition based on Correspondence Grouping"): every
// stage runs on the clouds and kd-trees the front end built, and is timed on its own.
#include "sw/recognize/recognizer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

#include <omp.h>

#include <pcl/common/transforms.h>
#include <pcl/correspondence.h>
#include <pcl/features/board.h>
#include <pcl/recognition/cg/geometric_consistency.h>
#include <pcl/recognition/cg/hough_3d.h>

#include "sw/core/cpu_clock.h"
#include "sw/core/error.h"
#include "sw/recognize/pcl_stages.h"

namespace covis {
namespace {

using recognize_detail::FrontEnd;
using recognize_detail::PclCloud;
using recognize_detail::PointT;
using RfCloud = pcl::PointCloud<pcl::ReferenceFrame>;
// CPU time of the process (all threads): the machine is shared, and CPU seconds do not grow with its load.
using Clock = ProcessCpuClock;
double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

void CheckPositive(double v, const char* name) {
  if (!(v > 0) || !std::isfinite(v)) throw InputError(std::string("RecognizerOptions: ") + name + " must be > 0 (got " + std::to_string(v) + ")");
}

// BOARD has no OpenMP variant in PCL 1.13; the keypoints are split into one chunk per thread, each chunk estimated
// by its own estimator over the shared kd-tree (whose searches are read-only).
RfCloud::Ptr BoardFrames(const FrontEnd& f, double radius, int threads) {
  RfCloud::Ptr out(new RfCloud);
  const int n = static_cast<int>(f.keypoints->size());
  int chunks = threads > 0 ? threads : std::max(1, omp_get_num_procs());
  chunks = std::max(1, std::min(chunks, n / 64));
  std::vector<RfCloud> parts(chunks);
#pragma omp parallel for num_threads(chunks) schedule(static, 1)
  for (int c = 0; c < chunks; ++c) {
    const int lo = static_cast<int>(static_cast<long>(n) * c / chunks), hi = static_cast<int>(static_cast<long>(n) * (c + 1) / chunks);
    PclCloud::Ptr part(new PclCloud);
    part->points.assign(f.keypoints->begin() + lo, f.keypoints->begin() + hi);
    part->width = static_cast<std::uint32_t>(hi - lo);
    part->height = 1;
    pcl::BOARDLocalReferenceFrameEstimation<PointT, pcl::Normal, pcl::ReferenceFrame> est;
    est.setFindHoles(true);
    est.setRadiusSearch(radius);
    est.setInputCloud(part);
    est.setInputNormals(f.normals);
    est.setSearchSurface(f.cloud);
    est.setSearchMethod(f.tree);
    est.compute(parts[c]);
  }
  for (auto& p : parts) *out += p;
  return out;
}

// The PCL unit test's error measure: every model point placed with `pose`, distance to the nearest scene point.
double PlacementRms(const PclCloud& model, const FrontEnd& scene, const Eigen::Matrix4f& pose) {
  PclCloud placed;
  pcl::transformPointCloud(model, placed, pose);
  pcl::Indices idx(1);
  std::vector<float> d2(1);
  double sum = 0;
  for (const auto& p : placed)
    if (scene.tree->nearestKSearch(p, 1, idx, d2) == 1) sum += d2[0];
  return std::sqrt(sum / static_cast<double>(placed.size()));
}

double KeypointRms(const FrontEnd& model, const FrontEnd& scene, const pcl::Correspondences& corrs, const Eigen::Matrix4f& pose) {
  if (corrs.empty()) return 0;
  double sum = 0;
  for (const auto& c : corrs) {
    const Eigen::Vector3f m = (*model.keypoints)[c.index_query].getVector3fMap();
    const Eigen::Vector3f s = (*scene.keypoints)[c.index_match].getVector3fMap();
    sum += ((pose.topLeftCorner<3, 3>() * m + pose.topRightCorner<3, 1>()) - s).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(corrs.size()));
}

cv::Mat FiniteRows(const pcl::PointCloud<pcl::SHOT352>& d, std::vector<int>* rows) {
  rows->clear();
  for (int i = 0; i < static_cast<int>(d.size()); ++i) {
    bool ok = true;
    for (int j = 0; j < 352 && ok; ++j) ok = std::isfinite(d[i].descriptor[j]);
    if (ok) rows->push_back(i);
  }
  cv::Mat out(static_cast<int>(rows->size()), 352, CV_32F);
  for (int k = 0; k < out.rows; ++k) std::memcpy(out.ptr<float>(k), d[(*rows)[k]].descriptor, sizeof(float) * 352);
  return out;
}

// Resolution-relative mode: every radius of *o is scaled by the model's resolution.
void ScaleToModelResolution(const PclCloud::Ptr& model, RecognizerOptions* o, RecognitionResult* r) {
  auto t0 = Clock::now();
  r->model_resolution = recognize_detail::CloudResolution(model);
  r->times.resolution = MsSince(t0);
  for (ShotOptions* s : {&o->model, &o->scene}) {
    s->sampling_radius *= r->model_resolution;
    s->shot_radius *= r->model_resolution;
  }
  o->rf_radius *= r->model_resolution;
  o->cg_size *= r->model_resolution;
}

void RecordFrontEnds(const FrontEnd& m, const FrontEnd& s, RecognitionResult* r) {
  StageTimes& t = r->times;
  t.model_normals = m.normals_ms;
  t.model_sampling = m.sampling_ms;
  t.model_descriptors = m.descriptors_ms;
  t.scene_normals = s.normals_ms;
  t.scene_sampling = s.sampling_ms;
  t.scene_descriptors = s.descriptors_ms;
  r->model_keypoints = static_cast<int>(m.keypoints->size());
  r->scene_keypoints = static_cast<int>(s.keypoints->size());
}

// Non-finite descriptors take no part (the tutorial skips such scene rows; its kd-tree drops such model rows), row
// numbers are mapped back to keypoint indices.
pcl::CorrespondencesPtr FindCorrespondences(const FrontEnd& m, const FrontEnd& s, const RecognizerOptions& o,
                                            CorrespondenceSearch* search, RecognitionResult* r) {
  auto t0 = Clock::now();
  std::vector<int> model_rows, scene_rows;
  const cv::Mat model_desc = FiniteRows(*m.descriptors, &model_rows);
  const cv::Mat scene_desc = FiniteRows(*s.descriptors, &scene_rows);
  r->model_finite_descriptors = model_desc.rows;
  r->scene_finite_descriptors = scene_desc.rows;
  pcl::CorrespondencesPtr corrs(new pcl::Correspondences);
  for (const DescriptorMatch& d : search->Nearest(model_desc, scene_desc))
    if (d.squared_distance < o.max_descriptor_distance_sq)
      corrs->emplace_back(model_rows[d.model_row], scene_rows[d.scene_row], d.squared_distance);
  r->times.search = MsSince(t0);
  r->times.search_fabric_ms = search->LastFabricMs();
  r->times.fabric_clock_mhz = search->FabricClockMhz();
  r->correspondences = static_cast<int>(corrs->size());
  return corrs;
}

// Instance hypotheses of the grouping: a pose and the correspondences that voted for it, per instance.
struct Groups {
  std::vector<Eigen::Matrix4f, Eigen::aligned_allocator<Eigen::Matrix4f>> poses;
  std::vector<pcl::Correspondences> clustered;
};

Groups GroupByHough(const FrontEnd& m, const FrontEnd& s, const pcl::CorrespondencesPtr& corrs, const RecognizerOptions& o,
                    StageTimes* t) {
  auto t0 = Clock::now();
  RfCloud::Ptr model_rf = BoardFrames(m, o.rf_radius, o.model.threads);
  RfCloud::Ptr scene_rf = BoardFrames(s, o.rf_radius, o.scene.threads);
  t->reference_frames = MsSince(t0);
  t0 = Clock::now();
  pcl::Hough3DGrouping<PointT, PointT, pcl::ReferenceFrame, pcl::ReferenceFrame> hough;
  hough.setHoughBinSize(o.cg_size);
  hough.setHoughThreshold(o.cg_threshold);
  hough.setUseInterpolation(o.hough_interpolation);
  hough.setUseDistanceWeight(false);
  hough.setInputCloud(m.keypoints);
  hough.setInputRf(model_rf);
  hough.setSceneCloud(s.keypoints);
  hough.setSceneRf(scene_rf);
  hough.setModelSceneCorrespondences(corrs);
  Groups groups;
  hough.recognize(groups.poses, groups.clustered);
  t->grouping = MsSince(t0);
  return groups;
}

Groups GroupByConsistency(const FrontEnd& m, const FrontEnd& s, const pcl::CorrespondencesPtr& corrs,
                          const RecognizerOptions& o, StageTimes* t) {
  auto t0 = Clock::now();
  pcl::GeometricConsistencyGrouping<PointT, PointT> gc;
  gc.setGCSize(o.cg_size);
  gc.setGCThreshold(static_cast<int>(o.cg_threshold));
  gc.setInputCloud(m.keypoints);
  gc.setSceneCloud(s.keypoints);
  gc.setModelSceneCorrespondences(corrs);
  Groups groups;
  gc.recognize(groups.poses, groups.clustered);
  t->grouping = MsSince(t0);
  return groups;
}

// One instance at the pose the grouping found (refined by ICP when asked for), with its error measures.
RecognizedInstance PlaceInstance(const FrontEnd& m, const FrontEnd& s, const Eigen::Matrix4f& grouped_pose,
                                 const pcl::Correspondences& cluster, const RecognizerOptions& o, StageTimes* t) {
  Eigen::Matrix4f pose = grouped_pose;
  RecognizedInstance inst;
  inst.correspondences = static_cast<int>(cluster.size());
  if (o.icp) {
    auto t0 = Clock::now();
    const recognize_detail::IcpResult icp = recognize_detail::RefineIcp(*m.cloud, s, pose, o.icp_max_iterations, o.icp_max_distance);
    if (icp.converged) {
      pose = icp.pose;
      inst.icp_refined = true;
      inst.icp_fitness = icp.fitness;
    }
    t->icp += MsSince(t0);
  }
  inst.R = pose.topLeftCorner<3, 3>().cast<double>();
  inst.t = pose.topRightCorner<3, 1>().cast<double>();
  auto t0 = Clock::now();
  inst.rms = PlacementRms(*m.cloud, s, pose);
  inst.keypoint_rms = KeypointRms(m, s, cluster, pose);
  t->rms += MsSince(t0);
  return inst;
}

}  // namespace

void RecognizerOptions::Check() const {
  model.Check();
  scene.Check();
  CheckPositive(max_descriptor_distance_sq, "max_descriptor_distance_sq");
  CheckPositive(rf_radius, "rf_radius");
  CheckPositive(cg_size, "cg_size");
  CheckPositive(cg_threshold, "cg_threshold");
  if (icp) {
    if (icp_max_iterations < 1) throw InputError("RecognizerOptions: icp_max_iterations must be >= 1");
    CheckPositive(icp_max_distance, "icp_max_distance");
  }
  if (search.empty()) throw InputError("RecognizerOptions: search backend name is empty");
}

RecognizerOptions RecognizerOptions::Tutorial() { return RecognizerOptions{}; }

RecognizerOptions RecognizerOptions::PclUnitTest(Grouping grouping) {
  RecognizerOptions o;
  o.model.sampling_radius = 0.005;
  o.scene.sampling_radius = 0.02;
  o.model.shot_radius = o.scene.shot_radius = 0.015;
  o.grouping = grouping;
  if (grouping == Grouping::kHough) {
    o.cg_size = 0.03;
    o.cg_threshold = 10;
  } else {
    o.cg_size = 0.001;
    o.cg_threshold = 25;
  }
  return o;
}

double RotationAngle(const Eigen::Matrix3d& R) {
  return std::acos(std::clamp((R.trace() - 1.0) / 2.0, -1.0, 1.0));
}

RecognitionResult Recognize(const Cloud& model, const Cloud& scene, const RecognizerOptions& options_in,
                            CorrespondenceSearch* search) {
  options_in.Check();
  recognize_detail::QuietPcl quiet;
  if (model.empty()) throw InputError("recognize: the model cloud has no finite point");
  if (scene.empty()) throw InputError("recognize: the scene cloud has no finite point");
  std::unique_ptr<CorrespondenceSearch> own_search;
  if (search == nullptr) {
    own_search = CreateCorrespondenceSearch(options_in.search);
    search = own_search.get();
  }
  RecognizerOptions o = options_in;
  const auto wall0 = std::chrono::steady_clock::now();
  RecognitionResult r;
  r.model_points = model.size();
  r.scene_points = scene.size();
  r.search_backend = search->Name();
  StageTimes& t = r.times;

  PclCloud::Ptr model_pcl = recognize_detail::ToPcl(model);
  PclCloud::Ptr scene_pcl = recognize_detail::ToPcl(scene);
  if (o.use_cloud_resolution) ScaleToModelResolution(model_pcl, &o, &r);
  const FrontEnd m = recognize_detail::RunFrontEnd(model_pcl, o.model, recognize_detail::GridOf(model));
  const FrontEnd s = recognize_detail::RunFrontEnd(scene_pcl, o.scene, recognize_detail::GridOf(scene));
  RecordFrontEnds(m, s, &r);
  const pcl::CorrespondencesPtr corrs = FindCorrespondences(m, s, o, search, &r);
  const Groups groups = o.grouping == Grouping::kHough ? GroupByHough(m, s, corrs, o, &t) : GroupByConsistency(m, s, corrs, o, &t);
  t.clustering = t.reference_frames + t.grouping;
  for (std::size_t i = 0; i < groups.poses.size(); ++i) {
    r.instances.push_back(PlaceInstance(m, s, groups.poses[i], groups.clustered[i], o, &t));
  }
  t.total = t.resolution + t.model_normals + t.scene_normals + t.model_sampling + t.scene_sampling +
            t.model_descriptors + t.scene_descriptors + t.search + t.clustering + t.icp;
  t.wall_total = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

void SaveRecognitionPly(const std::filesystem::path& path, const Cloud& model, const Cloud& scene,
                        const RecognitionResult& result) {
  static const std::array<std::uint8_t, 3> kPalette[] = {{230, 30, 30}, {30, 200, 30}, {40, 80, 240}, {240, 200, 20}, {200, 40, 220}, {20, 210, 210}};
  std::vector<Eigen::Vector3f> points = scene.points;
  std::vector<std::array<std::uint8_t, 3>> colors = scene.colors;
  if (colors.empty()) colors.assign(points.size(), {160, 160, 160});
  for (std::size_t i = 0; i < result.instances.size(); ++i) {
    const auto& inst = result.instances[i];
    const Eigen::Matrix3f R = inst.R.cast<float>();
    const Eigen::Vector3f tv = inst.t.cast<float>();
    for (const auto& p : model.points) {
      points.push_back(R * p + tv);
      colors.push_back(kPalette[i % std::size(kPalette)]);
    }
  }
  SaveColoredPly(path, points, colors);
}

}  // namespace covis

#if defined(__SANITIZE_ADDRESS__)
// ASan build only (-DCOVIS_SANITIZE=ON). Debian's libpcl_recognition.so.1.13 allocates its Hough voting space
// (pcl::recognition::HoughSpace3D, PCL_MAKE_ALIGNED_OPERATOR_NEW) with Eigen's class operator new, i.e. malloc(),
// and releases it from inside the same library through its shared_ptr with the global sized operator delete:
// ASan's alloc-dealloc-mismatch check aborts in Hough3DGrouping::recognize although no covis code touches that
// memory (both frames are in libpcl; with glibc operator delete is free(), so a normal build is unaffected).
// ASan has no suppression kind for this check, so it is switched off for the processes that run the recognizer;
// every other ASan check stays on, and ASAN_OPTIONS given at run time still override this default.
extern "C" __attribute__((visibility("default"), used)) const char* __asan_default_options() {
  return "alloc_dealloc_mismatch=0";
}
#endif
