#pragma once
// Internal to sw/recognize (pulls in PCL). A pcl::search::Search that answers each (query point, radius) radius
// search once and replays it afterwards, over a kd-tree it shares.
//
// Why: PCL's SHOTEstimation(OMP) first estimates a SHOT reference frame per keypoint with a
// SHOTLocalReferenceFrameEstimation it creates itself — without a search method, so it builds a second kd-tree over
// the whole surface — and then searches the very same neighbourhoods again for the descriptor. Computing the frames
// outside with this search and handing them to SHOT (setInputReferenceFrames) removes the second tree and answers
// the descriptor's searches from the frames' results.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <map>
#include <shared_mutex>
#include <tuple>
#include <vector>

#include <pcl/search/kdtree.h>
#include <pcl/search/search.h>

namespace covis::recognize_detail {

template <typename PointT>
class SharedRadiusSearch : public pcl::search::Search<PointT> {
 public:
  using Base = pcl::search::Search<PointT>;
  using typename Base::IndicesConstPtr;
  using typename Base::PointCloudConstPtr;
  using Base::nearestKSearch;
  using Base::radiusSearch;

  explicit SharedRadiusSearch(typename pcl::search::KdTree<PointT>::Ptr tree)
      : Base("SharedRadiusSearch", true), tree_(std::move(tree)) {
    this->input_ = tree_->getInputCloud();
    this->indices_ = tree_->getIndices();
  }

  void setInputCloud(const PointCloudConstPtr& cloud, const IndicesConstPtr& indices = IndicesConstPtr()) override {
    if (cloud != tree_->getInputCloud() || indices != tree_->getIndices()) tree_->setInputCloud(cloud, indices);
    this->input_ = cloud;
    this->indices_ = indices;
    std::unique_lock lock(mutex_);
    cache_.clear();
  }

  int nearestKSearch(const PointT& point, int k, pcl::Indices& k_indices,
                     std::vector<float>& k_sqr_distances) const override {
    return tree_->nearestKSearch(point, k, k_indices, k_sqr_distances);
  }

  int radiusSearch(const PointT& point, double radius, pcl::Indices& k_indices, std::vector<float>& k_sqr_distances,
                   unsigned int max_nn = 0) const override {
    const Key key{Bits(point.x), Bits(point.y), Bits(point.z), radius, max_nn};
    {
      std::shared_lock lock(mutex_);
      if (auto it = cache_.find(key); it != cache_.end()) {
        k_indices = it->second.indices;
        k_sqr_distances = it->second.sqr_distances;
        ++reused_;
        return static_cast<int>(k_indices.size());
      }
    }
    tree_->radiusSearch(point, radius, k_indices, k_sqr_distances, max_nn);
    // Nearest first, as the sorted kd-tree PCL's SHOT builds for its reference frames returns them: the frame's
    // sign disambiguation sums in that order, and a different order can flip a near-tie.
    std::vector<size_t> order(k_indices.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
      return k_sqr_distances[a] < k_sqr_distances[b] || (k_sqr_distances[a] == k_sqr_distances[b] && k_indices[a] < k_indices[b]);
    });
    pcl::Indices sorted_indices(order.size());
    std::vector<float> sorted_distances(order.size());
    for (size_t i = 0; i < order.size(); ++i) {
      sorted_indices[i] = k_indices[order[i]];
      sorted_distances[i] = k_sqr_distances[order[i]];
    }
    k_indices.swap(sorted_indices);
    k_sqr_distances.swap(sorted_distances);
    const int n = static_cast<int>(k_indices.size());
    ++searched_;
    std::unique_lock lock(mutex_);
    cache_.emplace(key, Entry{k_indices, k_sqr_distances});
    return n;
  }

  uint64_t searched() const { return searched_; }  // radius searches run on the tree
  uint64_t reused() const { return reused_; }      // radius searches answered from an earlier one

 private:
  static uint32_t Bits(float v) {
    uint32_t b;
    std::memcpy(&b, &v, sizeof b);
    return b;
  }
  using Key = std::tuple<uint32_t, uint32_t, uint32_t, double, unsigned>;
  struct Entry {
    pcl::Indices indices;
    std::vector<float> sqr_distances;
  };

  typename pcl::search::KdTree<PointT>::Ptr tree_;
  mutable std::shared_mutex mutex_;
  mutable std::map<Key, Entry> cache_;
  mutable std::atomic<uint64_t> searched_{0}, reused_{0};
};

}  // namespace covis::recognize_detail
