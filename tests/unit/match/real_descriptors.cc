#include "tests/unit/match/real_descriptors.h"

#include <map>
#include <random>

#include <opencv2/features2d.hpp>

#include "sw/match/knn_golden.h"
#include "tests/support/test_data.h"

namespace covis::test {
namespace {

cv::Mat Orb(const NamedImage& image) {
  cv::Mat grey = LoadGrayOrEmpty(image.path);
  if (grey.empty()) return cv::Mat();
  std::vector<cv::KeyPoint> kps;
  cv::Mat desc;
  cv::ORB::create(1000)->detectAndCompute(grey, cv::noArray(), kps, desc);
  return desc;
}

}  // namespace

const std::vector<DescriptorPair>& RealOrbPairs() {
  static const std::vector<DescriptorPair> pairs = [] {
    std::vector<DescriptorPair> out;
    std::vector<NamedImage> graf;
    for (const NamedImage& im : AllRealImages()) {
      if (im.name.rfind("graf", 0) == 0) graf.push_back(im);
    }
    if (graf.size() == 6) {
      const cv::Mat first = Orb(graf[0]);
      for (size_t i = 1; i < graf.size(); ++i) out.push_back({graf[0].name + "-" + graf[i].name, first, Orb(graf[i])});
    }
    const std::vector<NamedImage> kitti = KittiFrames(20);
    cv::Mat prev;
    for (size_t i = 0; i < kitti.size(); ++i) {
      cv::Mat cur = Orb(kitti[i]);
      if (i > 0) out.push_back({kitti[i - 1].name + "-" + kitti[i].name, prev, cur});
      prev = cur;
    }
    return out;
  }();
  return pairs;
}

const match::KnnResult& GoldenK4(size_t index) {
  static std::map<size_t, match::KnnResult> cache;
  auto it = cache.find(index);
  if (it == cache.end()) {
    const DescriptorPair& p = RealOrbPairs().at(index);
    it = cache.emplace(index, match::GoldenKnn(match::Metric::kHamming, p.query, p.train, match::kMaxK)).first;
  }
  return it->second;
}

match::KnnResult Prefix(const match::KnnResult& result, int k) {
  match::KnnResult out(k, result.queries);
  for (int q = 0; q < result.queries; ++q) {
    for (int r = 0; r < k; ++r) out.At(q, r) = result.At(q, r);
  }
  return out;
}

cv::Mat RandomDescriptors(int rows, int cols, int levels, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> dist(0, levels - 1);
  cv::Mat m(rows, cols, CV_8UC1);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) m.at<uint8_t>(r, c) = static_cast<uint8_t>(dist(rng));
  }
  return m;
}

}  // namespace covis::test
