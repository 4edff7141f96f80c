// Vitis-HLS-style C-simulation testbench for match_accel (csim_design in script.tcl; also built and run here as the
// ctest match_accel_tb). Returns 0 when the kernel equals a brute-force reference on every generated case.
//
// Descriptors are generated (no data files, so the vendor flow needs nothing but this tree): seeded random bits with
// few distinct values (many equal distances, to exercise the tie rule), and SHOT-sized byte vectors. The reference
// is written here from the contract (docs/kernels/match.md): k smallest distances, ties by ascending train index.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "hls/match/match_accel.h"
#include "hls/common/xorshift_tb.h"

namespace {

using covis::hls_tb::Next;

struct Set {
  int rows, dims;
  std::vector<uint8_t> bytes;
};

Set MakeSet(int rows, int dims, unsigned levels, uint32_t seed) {
  Set s{rows, dims, std::vector<uint8_t>(static_cast<size_t>(rows) * dims)};
  uint32_t st = seed;
  for (uint8_t& b : s.bytes) b = static_cast<uint8_t>(Next(&st) % levels);
  return s;
}

uint32_t Distance(const Set& a, int i, const Set& b, int j, bool l2) {
  uint32_t d = 0;
  for (int c = 0; c < a.dims; ++c) {
    const int x = a.bytes[static_cast<size_t>(i) * a.dims + c], y = b.bytes[static_cast<size_t>(j) * b.dims + c];
    if (l2) {
      d += static_cast<uint32_t>((x - y) * (x - y));
    } else {
      for (int v = x ^ y; v != 0; v &= v - 1) ++d;
    }
  }
  return d;
}

// Rows padded to whole 256-bit words, 8 bytes per beat, little endian (drivers/match/match_records.h PackRows).
void Pack(const Set& s, bool l2, hls::stream<MatchBeat>& out, bool last_at_end) {
  const int beats = 4 * (l2 ? (s.dims + 31) / 32 : 1);
  for (int r = 0; r < s.rows; ++r) {
    for (int w = 0; w < beats; ++w) {
      uint64_t v = 0;
      for (int b = 0; b < 8; ++b) {
        const int j = 8 * w + b;
        if (j < s.dims) v |= uint64_t{s.bytes[static_cast<size_t>(r) * s.dims + j]} << (8 * b);
      }
      MatchBeat beat;
      beat.data = v;
      beat.last = last_at_end && r + 1 == s.rows && w + 1 == beats ? 1 : 0;
      out.write(beat);
    }
  }
}

bool RunCase(const Set& q, const Set& t, bool l2, unsigned k, unsigned base, const char* name) {
  hls::stream<MatchBeat> src("src"), knn("knn");
  Pack(t, l2, src, false);
  Pack(q, l2, src, true);
  ap_uint<32> status = 0, cycles = 0;
  match_accel(src, knn, t.rows, q.rows, k, l2 ? 1 : 0, q.dims, base, 0, status, cycles);
  bool ok = status == 0 && src.empty() && knn.size() == static_cast<size_t>(q.rows) * k;
  int mismatches = 0;
  for (int i = 0; i < q.rows && ok; ++i) {
    // Reference: selection of the k smallest (distance, index) pairs.
    std::vector<bool> used(t.rows, false);
    for (unsigned r = 0; r < k; ++r) {
      int best = -1;
      uint32_t best_d = 0;
      for (int j = 0; j < t.rows; ++j) {
        if (used[j]) continue;
        const uint32_t d = Distance(q, i, t, j, l2);
        if (best < 0 || d < best_d) {
          best = j;
          best_d = d;
        }
      }
      const MatchBeat beat = knn.read();
      const uint64_t want = best < 0 ? ~uint64_t{0}
                                     : (uint64_t{best_d} << 32) | static_cast<uint32_t>(best + static_cast<int>(base));
      const bool last = i + 1 == q.rows && r + 1 == k;
      if (beat.data.to_uint64() != want || (beat.user != 0) != (r == 0) || (beat.last != 0) != last) ++mismatches;
      if (best >= 0) used[best] = true;
    }
  }
  ok = ok && mismatches == 0;
  std::printf("%-28s %4d x %4d x %3d k=%u: status 0x%X, %d mismatches, %u iterations: %s\n", name, q.rows, t.rows,
              q.dims, k, status.to_uint(), mismatches, cycles.to_uint(), ok ? "PASS" : "FAIL");
  return ok;
}

bool RunBadK() {
  hls::stream<MatchBeat> src("src"), knn("knn");
  MatchBeat beat;
  beat.data = 0;
  src.write(beat);
  ap_uint<32> status = 0, cycles = 7;
  match_accel(src, knn, 1, 1, 5, 0, 32, 0, 0, status, cycles);
  const bool ok = status == kMatchStatusBadK && cycles == 0 && src.size() == 1 && knn.empty();
  std::printf("%-28s: %s\n", "k = 5 refused", ok ? "PASS" : "FAIL");
  return ok;
}

}  // namespace

int main() {
  bool ok = true;
  ok &= RunCase(MakeSet(2 * kMatchLanes + 3, 32, 4, 1), MakeSet(300, 32, 4, 2), false, 2, 0, "hamming, ties");
  ok &= RunCase(MakeSet(7, 32, 256, 3), MakeSet(3, 32, 256, 4), false, 4, 1000, "hamming, n_train < k");
  ok &= RunCase(MakeSet(kMatchL2Lanes + 5, 352, 256, 5), MakeSet(120, 352, 256, 6), true, 3, 0, "squared L2, SHOT size");
  ok &= RunCase(MakeSet(9, 40, 3, 7), MakeSet(50, 40, 3, 8), true, 2, 5, "squared L2, 40 dims, ties");
  ok &= RunBadK();
  std::printf("match_accel_tb: %s\n", ok ? "PASS" : "FAIL");
  return ok ? 0 : 1;
}
