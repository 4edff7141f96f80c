#include "sw/match/bf_engine.h"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "sw/core/error.h"
#include "sw/match/knn_golden.h"

// x86 builds are compiled for the baseline ISA; the hot loops get clones for popcnt / AVX2 hosts chosen at load
// time, so one binary is fast on this host and still runs anywhere. ARM builds use the compiler's own popcount.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define COVIS_MATCH_CLONES __attribute__((target_clones("arch=x86-64-v3", "popcnt", "default")))
#else
#define COVIS_MATCH_CLONES
#endif

namespace covis::match {

void BfEngineOptions::Check() const {
  if (train_tile < 1 || train_tile > (1 << 20) || query_block < 1 || query_block > (1 << 20)) {
    throw InputError("BfEngineOptions: train_tile and query_block must be in 1..2^20, got " +
                     std::to_string(train_tile) + " and " + std::to_string(query_block));
  }
}

namespace {

// Hamming over `words` 64-bit words of a query block against one train tile. Train rows arrive in ascending
// order for every query, which KnnInsert's tie rule relies on.
COVIS_MATCH_CLONES
void HammingTile(const uint64_t* q, int nq, const uint64_t* t, int t_begin, int t_end, int words, KnnEntry* best,
                 int k) {
  if (words == 4) {  // 256-bit ORB: fully unrolled
    for (int j = t_begin; j < t_end; ++j) {
      const uint64_t* tr = t + static_cast<size_t>(j) * 4;
      const uint64_t t0 = tr[0], t1 = tr[1], t2 = tr[2], t3 = tr[3];
      for (int i = 0; i < nq; ++i) {
        const uint64_t* qr = q + static_cast<size_t>(i) * 4;
        const uint32_t d = static_cast<uint32_t>(__builtin_popcountll(qr[0] ^ t0) + __builtin_popcountll(qr[1] ^ t1) +
                                                 __builtin_popcountll(qr[2] ^ t2) + __builtin_popcountll(qr[3] ^ t3));
        KnnEntry* b = best + static_cast<size_t>(i) * k;
        if (d < b[k - 1].distance) KnnInsert(b, k, j, d);
      }
    }
    return;
  }
  for (int j = t_begin; j < t_end; ++j) {
    const uint64_t* tr = t + static_cast<size_t>(j) * words;
    for (int i = 0; i < nq; ++i) {
      const uint64_t* qr = q + static_cast<size_t>(i) * words;
      uint32_t d = 0;
      for (int w = 0; w < words; ++w) d += static_cast<uint32_t>(__builtin_popcountll(qr[w] ^ tr[w]));
      KnnEntry* b = best + static_cast<size_t>(i) * k;
      if (d < b[k - 1].distance) KnnInsert(b, k, j, d);
    }
  }
}

// Dot products of a block of up to 4 queries with one train tile, int16 lanes, int32 sums (exact: 352 * 255^2
// < 2^31). `dims` is a multiple of 32 (zero padded), which lets the compiler vectorise without a tail.
COVIS_MATCH_CLONES
void L2Tile(const int16_t* q, const uint32_t* qn, int nq, const int16_t* t, const uint32_t* tn, int t_begin, int t_end,
            int dims, KnnEntry* best, int k) {
  for (int i0 = 0; i0 < nq; i0 += 4) {
    const int n = std::min(4, nq - i0);
    const int16_t* q0 = q + static_cast<size_t>(i0) * dims;
    const int16_t* q1 = n > 1 ? q0 + dims : q0;
    const int16_t* q2 = n > 2 ? q0 + 2 * dims : q0;
    const int16_t* q3 = n > 3 ? q0 + 3 * dims : q0;
    for (int j = t_begin; j < t_end; ++j) {
      const int16_t* tr = t + static_cast<size_t>(j) * dims;
      int32_t s0 = 0, s1 = 0, s2 = 0, s3 = 0;
      for (int c = 0; c < dims; ++c) {
        const int32_t v = tr[c];
        s0 += v * q0[c];
        s1 += v * q1[c];
        s2 += v * q2[c];
        s3 += v * q3[c];
      }
      const int32_t s[4] = {s0, s1, s2, s3};
      for (int i = 0; i < n; ++i) {
        const uint32_t d = qn[i0 + i] + tn[j] - 2u * static_cast<uint32_t>(s[i]);
        KnnEntry* b = best + static_cast<size_t>(i0 + i) * k;
        if (d < b[k - 1].distance) KnnInsert(b, k, j, d);
      }
    }
  }
}

class BfEngine final : public KnnEngine {
 public:
  explicit BfEngine(const BfEngineOptions& options) : options_(options) { options_.Check(); }

  std::string Name() const override { return "bf"; }

  void SetTrain(Metric metric, const DescriptorView& train) override {
    if (train.rows > 0) CheckDims(metric, train.dims, "train descriptors");
    metric_ = metric;
    rows_ = train.rows;
    dims_ = train.dims;
    if (metric == Metric::kHamming) {
      words_ = (dims_ + 7) / 8;
      train_bits_.assign(static_cast<size_t>(rows_) * words_, 0);
      for (int r = 0; r < rows_; ++r) PackBits(train.Row(r), &train_bits_[static_cast<size_t>(r) * words_]);
    } else {
      padded_ = (dims_ + 31) / 32 * 32;
      train_wide_.assign(static_cast<size_t>(rows_) * padded_, 0);
      train_norms_.resize(rows_);
      for (int r = 0; r < rows_; ++r) train_norms_[r] = Widen(train.Row(r), &train_wide_[static_cast<size_t>(r) * padded_]);
    }
  }

  KnnResult Search(const DescriptorView& query, int k) override {
    CheckK(k);
    KnnResult result(k, query.rows);
    if (query.rows == 0 || rows_ == 0) return result;
    if (query.dims != dims_) {
      throw InputError("bf k-NN: query descriptors have " + std::to_string(query.dims) +
                       " columns but train descriptors " + std::to_string(dims_));
    }
    const int block = options_.query_block;
    const int tile = options_.train_tile;
    if (metric_ == Metric::kHamming) {
      std::vector<uint64_t> qbits(static_cast<size_t>(block) * words_);
      for (int q0 = 0; q0 < query.rows; q0 += block) {
        const int nq = std::min(block, query.rows - q0);
        for (int i = 0; i < nq; ++i) PackBits(query.Row(q0 + i), &qbits[static_cast<size_t>(i) * words_]);
        for (int t0 = 0; t0 < rows_; t0 += tile) {
          HammingTile(qbits.data(), nq, train_bits_.data(), t0, std::min(rows_, t0 + tile), words_, &result.At(q0, 0), k);
        }
      }
    } else {
      std::vector<int16_t> qwide(static_cast<size_t>(block) * padded_, 0);
      std::vector<uint32_t> qnorm(block);
      for (int q0 = 0; q0 < query.rows; q0 += block) {
        const int nq = std::min(block, query.rows - q0);
        for (int i = 0; i < nq; ++i) qnorm[i] = Widen(query.Row(q0 + i), &qwide[static_cast<size_t>(i) * padded_]);
        for (int t0 = 0; t0 < rows_; t0 += tile) {
          L2Tile(qwide.data(), qnorm.data(), nq, train_wide_.data(), train_norms_.data(), t0, std::min(rows_, t0 + tile),
                 padded_, &result.At(q0, 0), k);
        }
      }
    }
    return result;
  }

 private:
  void PackBits(const uint8_t* row, uint64_t* out) const {
    std::memset(out, 0, sizeof(uint64_t) * words_);
    std::memcpy(out, row, dims_);  // unused tail bytes stay 0 in both operands, so they add nothing
  }

  uint32_t Widen(const uint8_t* row, int16_t* out) const {
    uint32_t norm = 0;
    for (int c = 0; c < dims_; ++c) {
      out[c] = row[c];
      norm += static_cast<uint32_t>(row[c]) * row[c];
    }
    return norm;
  }

  BfEngineOptions options_;
  Metric metric_ = Metric::kHamming;
  int rows_ = 0;
  int dims_ = 0;
  int words_ = 0;
  int padded_ = 0;
  std::vector<uint64_t> train_bits_;
  std::vector<int16_t> train_wide_;
  std::vector<uint32_t> train_norms_;
};

}  // namespace

std::unique_ptr<KnnEngine> CreateBfEngine(const BfEngineOptions& options) { return std::make_unique<BfEngine>(options); }

}  // namespace covis::match
