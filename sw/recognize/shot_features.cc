// The descriptor front end on PCL: normals (NormalEstimationOMP, k-neighbourhood), uniform-sampling keypoints and
// SHOT352 (SHOTEstimationOMP), all searching one shared kd-tree of the cloud.
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include <pcl/features/normal_3d_omp.h>
#include <pcl/features/shot_lrf_omp.h>
#include <pcl/features/shot_omp.h>
#include <pcl/filters/uniform_sampling.h>
#include <pcl/search/kdtree.h>
#include <pcl/search/organized.h>

#include "sw/core/cpu_clock.h"
#include "sw/core/error.h"
#include "sw/recognize/pcl_stages.h"
#include "sw/recognize/shared_radius_search.h"
#include "sw/recognize/shot_features.h"

namespace covis {

void ShotOptions::Check() const {
  if (normal_k < 3) throw InputError("ShotOptions: normal_k must be >= 3 (got " + std::to_string(normal_k) + ")");
  if (!(sampling_radius > 0) || !std::isfinite(sampling_radius))
    throw InputError("ShotOptions: sampling_radius must be > 0 (got " + std::to_string(sampling_radius) + ")");
  if (!(shot_radius > 0) || !std::isfinite(shot_radius))
    throw InputError("ShotOptions: shot_radius must be > 0 (got " + std::to_string(shot_radius) + ")");
  if (threads < 0) throw InputError("ShotOptions: threads must be >= 0 (got " + std::to_string(threads) + ")");
}

ShotOptions ShotOptions::TutorialModel() {
  ShotOptions o;
  o.sampling_radius = 0.01;
  return o;
}
ShotOptions ShotOptions::TutorialScene() {
  ShotOptions o;
  o.sampling_radius = 0.03;
  return o;
}

int ShotFeatures::FiniteCount() const {
  int n = 0;
  for (auto f : finite) n += f ? 1 : 0;
  return n;
}

cv::Mat ShotFeatures::FiniteDescriptors(std::vector<int>* rows) const {
  cv::Mat out(FiniteCount(), kDims, CV_32F);
  if (rows) rows->clear();
  int k = 0;
  for (int i = 0; i < descriptors.rows; ++i) {
    if (!finite[i]) continue;
    descriptors.row(i).copyTo(out.row(k++));
    if (rows) rows->push_back(i);
  }
  return out;
}

namespace recognize_detail {
namespace {

// CPU time of the process (all threads): the machine is shared, and CPU seconds do not grow with its load.
using Clock = ProcessCpuClock;
double MsSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

}  // namespace

PclCloud::Ptr ToPcl(const Cloud& cloud) {
  PclCloud::Ptr out(new PclCloud);
  out->resize(cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const auto& p = cloud.points[i];
    (*out)[i] = PointT(p.x(), p.y(), p.z());
  }
  out->width = static_cast<std::uint32_t>(out->size());
  out->height = 1;
  out->is_dense = true;  // Cloud holds finite points only
  return out;
}

OrganizedGrid GridOf(const Cloud& cloud) {
  if (cloud.source_height <= 1 || cloud.pixels.size() != cloud.size()) return {};
  return OrganizedGrid{cloud.source_width, cloud.source_height, &cloud.pixels};
}

namespace {

// Normals searched in the image grid: the points go back to their pixels (NaN elsewhere), PCL's organised-neighbour
// search finds the k neighbours, and the normals are gathered back in point order.
void OrganizedNormals(const PclCloud& cloud, const OrganizedGrid& grid, const ShotOptions& options,
                      pcl::PointCloud<pcl::Normal>& normals) {
  PclCloud::Ptr image(new PclCloud(static_cast<std::uint32_t>(grid.width), static_cast<std::uint32_t>(grid.height)));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (auto& p : *image) p = PointT(nan, nan, nan);
  image->is_dense = false;
  for (std::size_t i = 0; i < cloud.size(); ++i) (*image)[(*grid.pixels)[i]] = cloud[i];
  pcl::search::OrganizedNeighbor<PointT>::Ptr search(new pcl::search::OrganizedNeighbor<PointT>);
  pcl::NormalEstimationOMP<PointT, pcl::Normal> est(static_cast<unsigned>(options.threads));
  est.setKSearch(options.normal_k);
  est.setSearchMethod(search);
  est.setInputCloud(image);
  pcl::PointCloud<pcl::Normal> image_normals;
  est.compute(image_normals);
  normals.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) normals[i] = image_normals[(*grid.pixels)[i]];
  normals.width = static_cast<std::uint32_t>(cloud.size());
  normals.height = 1;
}

}  // namespace

FrontEnd RunFrontEnd(PclCloud::Ptr cloud, const ShotOptions& options, const OrganizedGrid& grid) {
  options.Check();
  if (!cloud || cloud->empty()) throw InputError("recognition front end: empty cloud");
  QuietPcl quiet;
  FrontEnd f;
  f.cloud = cloud;

  auto t0 = Clock::now();
  f.tree.reset(new pcl::search::KdTree<PointT>(false));
  f.tree->setInputCloud(cloud);
  f.normals.reset(new pcl::PointCloud<pcl::Normal>);
  if (options.organized_normals && grid.pixels != nullptr && grid.height > 1) {
    OrganizedNormals(*cloud, grid, options, *f.normals);
  } else {
    pcl::NormalEstimationOMP<PointT, pcl::Normal> normal_est(static_cast<unsigned>(options.threads));
    normal_est.setKSearch(options.normal_k);
    normal_est.setSearchMethod(f.tree);
    normal_est.setInputCloud(cloud);
    normal_est.compute(*f.normals);
  }
  f.normals_ms = MsSince(t0);

  t0 = Clock::now();
  f.keypoints.reset(new PclCloud);
  pcl::UniformSampling<PointT> sampling;
  sampling.setInputCloud(cloud);
  sampling.setRadiusSearch(options.sampling_radius);
  sampling.filter(*f.keypoints);
  f.sampling_ms = MsSince(t0);

  t0 = Clock::now();
  f.descriptors.reset(new pcl::PointCloud<pcl::SHOT352>);
  pcl::SHOTEstimationOMP<PointT, pcl::Normal, pcl::SHOT352> shot(static_cast<unsigned>(options.threads));
  shot.setRadiusSearch(options.shot_radius);
  shot.setInputCloud(f.keypoints);
  shot.setInputNormals(f.normals);
  shot.setSearchSurface(cloud);
  if (options.share_neighbourhoods) {
    // The reference frames SHOT would estimate internally (same estimator, radius, keypoints and surface), but on
    // the shared tree and with their neighbourhoods kept for the descriptor (shared_radius_search.h).
    auto shared = std::make_shared<SharedRadiusSearch<PointT>>(f.tree);
    pcl::SHOTLocalReferenceFrameEstimationOMP<PointT, pcl::ReferenceFrame> lrf;
    lrf.setNumberOfThreads(static_cast<unsigned>(options.threads));
    lrf.setRadiusSearch(options.shot_radius);
    lrf.setInputCloud(f.keypoints);
    lrf.setSearchSurface(cloud);
    lrf.setSearchMethod(shared);
    pcl::PointCloud<pcl::ReferenceFrame>::Ptr frames(new pcl::PointCloud<pcl::ReferenceFrame>);
    lrf.compute(*frames);
    shot.setInputReferenceFrames(frames);
    shot.setSearchMethod(shared);
    shot.compute(*f.descriptors);
    f.radius_searches = shared->searched();
    f.radius_searches_reused = shared->reused();
  } else {
    shot.setSearchMethod(f.tree);  // the tree already indexes the surface, so PCL does not rebuild it
    shot.compute(*f.descriptors);
  }
  f.descriptors_ms = MsSince(t0);
  if (f.descriptors->size() != f.keypoints->size())
    throw std::runtime_error("SHOT352 returned " + std::to_string(f.descriptors->size()) + " descriptors for " +
                             std::to_string(f.keypoints->size()) + " keypoints");
  return f;
}

FrontEnd RunFrontEnd(const Cloud& cloud, const ShotOptions& options) {
  if (cloud.empty()) throw InputError("recognition front end: empty cloud");
  return RunFrontEnd(ToPcl(cloud), options, GridOf(cloud));
}

double CloudResolution(const PclCloud::ConstPtr& cloud) {
  pcl::search::KdTree<PointT> tree(false);
  tree.setInputCloud(cloud);
  pcl::Indices idx(2);
  std::vector<float> d2(2);
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < cloud->size(); ++i) {
    if (tree.nearestKSearch(static_cast<pcl::index_t>(i), 2, idx, d2) == 2) {
      sum += std::sqrt(static_cast<double>(d2[1]));
      ++n;
    }
  }
  if (n == 0) throw InputError("cloud resolution: no point has a neighbour (cloud of " + std::to_string(cloud->size()) + " points)");
  return sum / static_cast<double>(n);
}

ShotFeatures ToShotFeatures(const FrontEnd& front) {
  ShotFeatures out;
  const int n = static_cast<int>(front.keypoints->size());
  out.keypoints.reserve(n);
  for (const auto& p : *front.keypoints) out.keypoints.emplace_back(p.x, p.y, p.z);
  out.descriptors.create(n, ShotFeatures::kDims, CV_32F);
  out.finite.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    const float* d = (*front.descriptors)[i].descriptor;
    float* row = out.descriptors.ptr<float>(i);
    bool ok = true;
    for (int j = 0; j < ShotFeatures::kDims; ++j) {
      row[j] = d[j];
      ok = ok && std::isfinite(d[j]);
    }
    out.finite[i] = ok ? 1 : 0;
  }
  return out;
}

}  // namespace recognize_detail

ShotFeatures ComputeShotFeatures(const Cloud& cloud, const ShotOptions& options) {
  return recognize_detail::ToShotFeatures(recognize_detail::RunFrontEnd(cloud, options));
}

ShotFeatures ComputeShotFeatures(const std::filesystem::path& cloud_file, const ShotOptions& options) {
  options.Check();
  return ComputeShotFeatures(LoadCloud(cloud_file), options);
}

}  // namespace covis
