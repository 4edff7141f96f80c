// The FLANN backend exactly as PCL's correspondence-grouping tutorial runs it, and the backend factory.
#include <algorithm>
#include <cstring>
#include <map>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_types.h>

#include "sw/core/error.h"
#include "sw/recognize/correspondence_search.h"

namespace covis {
namespace {

pcl::PointCloud<pcl::SHOT352>::Ptr ToShotCloud(const cv::Mat& rows) {
  pcl::PointCloud<pcl::SHOT352>::Ptr cloud(new pcl::PointCloud<pcl::SHOT352>);
  cloud->resize(rows.rows);
  for (int i = 0; i < rows.rows; ++i) std::memcpy((*cloud)[i].descriptor, rows.ptr<float>(i), sizeof(float) * 352);
  cloud->width = static_cast<std::uint32_t>(rows.rows);
  cloud->height = 1;
  cloud->is_dense = true;  // callers pass finite rows only
  return cloud;
}

class FlannSearch final : public CorrespondenceSearch {
 public:
  std::string Name() const override { return "flann"; }

  std::vector<DescriptorMatch> Nearest(const cv::Mat& model, const cv::Mat& scene) override {
    if (model.type() != CV_32F || scene.type() != CV_32F || model.cols != 352 || scene.cols != 352)
      throw InputError("flann search: descriptors must be CV_32F with 352 columns (SHOT352)");
    std::vector<DescriptorMatch> out;
    if (model.rows == 0 || scene.rows == 0) return out;
    pcl::KdTreeFLANN<pcl::SHOT352> tree;
    tree.setInputCloud(ToShotCloud(model));
    pcl::SHOT352 query;
    pcl::Indices index(1);
    std::vector<float> d2(1);
    out.reserve(scene.rows);
    for (int i = 0; i < scene.rows; ++i) {
      std::memcpy(query.descriptor, scene.ptr<float>(i), sizeof(float) * 352);
      if (tree.nearestKSearch(query, 1, index, d2) == 1) out.push_back({i, static_cast<int>(index[0]), d2[0]});
    }
    return out;
  }
};

}  // namespace

std::unique_ptr<CorrespondenceSearch> CreateFlannSearch() { return std::make_unique<FlannSearch>(); }

namespace {
std::map<std::string, CorrespondenceSearchFactory>& Registry() {
  static std::map<std::string, CorrespondenceSearchFactory> registry;
  return registry;
}
}  // namespace

CorrespondenceSearchRegistration::CorrespondenceSearchRegistration(const std::string& name,
                                                                   CorrespondenceSearchFactory factory) {
  Registry()[name] = std::move(factory);
}

#ifndef COVIS_RECOGNIZE_HAVE_MATCHER
std::unique_ptr<CorrespondenceSearch> CreateExactMatcherSearch() {
  throw InputError("correspondence search 'exact' needs covis::Matcher (sw/match), which this build does not have");
}
std::unique_ptr<CorrespondenceSearch> CreateAcceleratedMatcherSearch(const accel::AccelOptions&) {
  throw InputError("correspondence search 'accel' needs covis::Matcher (sw/match), which this build does not have");
}
#endif

std::vector<std::string> CorrespondenceSearchBackends() {
  std::vector<std::string> names = {"flann"};
#ifdef COVIS_RECOGNIZE_HAVE_MATCHER
  names.push_back("exact");
  names.push_back("accel");
#endif
  for (const auto& [name, factory] : Registry()) names.push_back(name);
  return names;
}

std::unique_ptr<CorrespondenceSearch> CreateCorrespondenceSearch(const std::string& backend,
                                                                 const accel::AccelOptions& accel) {
  if (backend == "flann") return CreateFlannSearch();
#ifdef COVIS_RECOGNIZE_HAVE_MATCHER
  if (backend == "exact") return CreateExactMatcherSearch();
  if (backend == "accel" || backend.rfind("accel:", 0) == 0) {
    const std::string on = backend == "accel" ? "sim" : backend.substr(6);
    if (on != "sim" && on != "board" && on != "auto") {
      throw InputError("accelerated correspondence search '" + on + "': expected sim, board or auto");
    }
    accel::AccelOptions o = accel;
    o.backend = accel::ParseBackend(on);
    return CreateAcceleratedMatcherSearch(o);
  }
#endif
  if (auto it = Registry().find(backend); it != Registry().end()) return it->second();
  std::string names;
  for (const auto& n : CorrespondenceSearchBackends()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("unknown or unavailable correspondence search backend '" + backend + "' (this build has: " + names + ")");
}

}  // namespace covis
