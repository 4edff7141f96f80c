#include "sw/match/knn_golden.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <sstream>
#include <string>

#include "sw/core/error.h"

namespace covis::match {

void CheckK(int k) {
  if (k < 1 || k > kMaxK) {
    throw InputError("k-NN: k must be in 1.." + std::to_string(kMaxK) + ", got " + std::to_string(k));
  }
}

void CheckDims(Metric metric, int dims, const char* what) {
  const int max_dims = metric == Metric::kHamming ? kMaxHammingBytes : kMaxL2Dims;
  if (dims < 1 || dims > max_dims) {
    std::ostringstream msg;
    msg << what << ": " << (metric == Metric::kHamming ? "binary descriptors must have 1.." : "vectors must have 1..")
        << max_dims << (metric == Metric::kHamming ? " bytes" : " dimensions") << ", got " << dims;
    throw InputError(msg.str());
  }
}

DescriptorView ViewOf(const cv::Mat& descriptors, const char* what) {
  DescriptorView v;
  if (descriptors.empty()) {
    v.dims = descriptors.cols;
    return v;
  }
  if (descriptors.type() != CV_8UC1 || descriptors.dims != 2) {
    throw InputError(std::string(what) + ": expected a 2-D CV_8UC1 matrix (one descriptor per row), got type " +
                     cv::typeToString(descriptors.type()));
  }
  v.data = descriptors.ptr<uint8_t>(0);
  v.rows = descriptors.rows;
  v.dims = descriptors.cols;
  v.stride = descriptors.step[0];
  return v;
}

uint32_t GoldenDistance(Metric metric, const uint8_t* a, const uint8_t* b, int dims) {
  uint32_t d = 0;
  if (metric == Metric::kHamming) {
    int i = 0;
    for (; i + 8 <= dims; i += 8) {
      uint64_t x, y;
      std::memcpy(&x, a + i, 8);
      std::memcpy(&y, b + i, 8);
      d += static_cast<uint32_t>(std::popcount(x ^ y));
    }
    for (; i < dims; ++i) d += static_cast<uint32_t>(std::popcount(static_cast<uint8_t>(a[i] ^ b[i])));
  } else {
    for (int i = 0; i < dims; ++i) {
      const int diff = static_cast<int>(a[i]) - static_cast<int>(b[i]);
      d += static_cast<uint32_t>(diff * diff);
    }
  }
  return d;
}

KnnResult GoldenKnn(Metric metric, const DescriptorView& query, const DescriptorView& train, int k) {
  CheckK(k);
  if (query.rows > 0) CheckDims(metric, query.dims, "query descriptors");
  if (train.rows > 0) CheckDims(metric, train.dims, "train descriptors");
  if (query.rows > 0 && train.rows > 0 && query.dims != train.dims) {
    throw InputError("k-NN: query descriptors have " + std::to_string(query.dims) + " columns but train descriptors " +
                     std::to_string(train.dims));
  }
  KnnResult result(k, query.rows);
  for (int q = 0; q < query.rows; ++q) {
    KnnEntry* best = &result.At(q, 0);
    for (int t = 0; t < train.rows; ++t) {
      KnnInsert(best, k, t, GoldenDistance(metric, query.Row(q), train.Row(t), query.dims));
    }
  }
  return result;
}

KnnResult GoldenKnn(Metric metric, const cv::Mat& query, const cv::Mat& train, int k) {
  return GoldenKnn(metric, ViewOf(query, "query descriptors"), ViewOf(train, "train descriptors"), k);
}

std::vector<std::vector<cv::DMatch>> ToDMatches(const KnnResult& result, double distance_scale, bool sqrt_distance) {
  std::vector<std::vector<cv::DMatch>> out(result.queries);
  for (int q = 0; q < result.queries; ++q) {
    for (int r = 0; r < result.k; ++r) {
      const KnnEntry& e = result.At(q, r);
      if (e.train == kNoNeighbour) break;
      double d = static_cast<double>(e.distance) * distance_scale;
      if (sqrt_distance) d = std::sqrt(d);
      out[q].emplace_back(q, e.train, 0, static_cast<float>(d));
    }
  }
  return out;
}

namespace {

void CheckFloatDescriptors(const cv::Mat& m, const char* what) {
  if (m.empty()) return;
  if (m.type() != CV_32FC1 || m.dims != 2) {
    throw InputError(std::string(what) + ": expected CV_32FC1 descriptors, got type " + cv::typeToString(m.type()));
  }
  for (int r = 0; r < m.rows; ++r) {
    const float* p = m.ptr<float>(r);
    for (int c = 0; c < m.cols; ++c) {
      if (!std::isfinite(p[c])) {
        throw InputError(std::string(what) + ": descriptor " + std::to_string(r) + " has a non-finite value in dimension " +
                         std::to_string(c));
      }
    }
  }
}

}  // namespace

std::vector<std::vector<cv::DMatch>> FloatReferenceKnn(const cv::Mat& query, const cv::Mat& train, int k) {
  CheckK(k);
  CheckFloatDescriptors(query, "query descriptors");
  CheckFloatDescriptors(train, "train descriptors");
  if (!query.empty() && !train.empty() && query.cols != train.cols) {
    throw InputError("float k-NN: query descriptors have " + std::to_string(query.cols) +
                     " columns but train descriptors " + std::to_string(train.cols));
  }
  std::vector<std::vector<cv::DMatch>> out(query.empty() ? 0 : query.rows);
  const int train_rows = train.empty() ? 0 : train.rows;
  std::vector<std::pair<double, int>> best;
  for (int q = 0; q < static_cast<int>(out.size()); ++q) {
    best.assign(k, {INFINITY, -1});
    const float* a = query.ptr<float>(q);
    for (int t = 0; t < train_rows; ++t) {
      const float* b = train.ptr<float>(t);
      double d = 0.0;
      for (int c = 0; c < query.cols; ++c) {
        const double diff = static_cast<double>(a[c]) - static_cast<double>(b[c]);
        d += diff * diff;
      }
      if (!(d < best[k - 1].first)) continue;
      int i = k - 1;
      while (i > 0 && best[i - 1].first > d) {
        best[i] = best[i - 1];
        --i;
      }
      best[i] = {d, t};
    }
    for (const auto& [d, t] : best) {
      if (t < 0) break;
      out[q].emplace_back(q, t, 0, static_cast<float>(d));
    }
  }
  return out;
}

}  // namespace covis::match
