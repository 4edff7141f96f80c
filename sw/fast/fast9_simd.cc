#include "sw/fast/fast9_simd.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include <opencv2/core/hal/intrin.hpp>

// Structure: rows are scored one at a time into a ring of three score lines (score = FAST score of a corner,
// 0 for a non-corner: a score-0 corner can never win the strict NMS, so it may be dropped), and the line above
// is non-max-suppressed as soon as the line below it is known. Both passes work on blocks of SIMD lanes:
//  - scoring: a necessary condition first (a 9-arc always holds two compass points 4 apart: (0|8)&(4|12)),
//    then, for blocks where any lane passes, the exact score of all lanes as max over the 16 arcs of the arc
//    minimum of the saturated differences |p - v| (one polarity at a time), built as a doubling min-tree.
//    Saturation is exact here: a negative arc minimum can never exceed the threshold (t >= 0).
//  - NMS: the centre line against its 8 shifted neighbours, then the set lanes are emitted in x order.
// A line shorter than one block is done by the scalar code, which is also the whole path when !CV_SIMD.
// Any lane count works (16 for SSE2/NEON, 32 for AVX2 builds): only v_signmask limits it to <= 32.

namespace covis::internal {
namespace {

constexpr int kRingDx[16] = {0, 1, 2, 3, 3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1};
constexpr int kRingDy[16] = {3, 3, 2, 1, 0, -1, -2, -3, -3, -3, -2, -1, 0, 1, 2, 3};

// Scalar score of the pixel at p (0 if not a corner at `threshold`, else its FAST score, which may be 0).
inline uint8_t ScalarScore(const uint8_t* p, const int ofs[16], int threshold) {
  const int v = p[0];
  const int hi = v + threshold;
  const int lo = v - threshold;
  const int p0 = p[ofs[0]], p4 = p[ofs[4]], p8 = p[ofs[8]], p12 = p[ofs[12]];
  const bool maybe_bright = (p0 > hi || p8 > hi) && (p4 > hi || p12 > hi);
  const bool maybe_dark = (p0 < lo || p8 < lo) && (p4 < lo || p12 < lo);
  if (!maybe_bright && !maybe_dark) return 0;
  int bright[16], dark[16];
  for (int k = 0; k < 16; ++k) {
    const int d = p[ofs[k]] - v;
    bright[k] = d;
    dark[k] = -d;
  }
  int best = -1024;
  for (int start = 0; start < 16; ++start) {
    int mb = bright[start], md = dark[start];
    for (int k = 1; k < 9; ++k) {
      mb = std::min(mb, bright[(start + k) & 15]);
      md = std::min(md, dark[(start + k) & 15]);
    }
    best = std::max(best, std::max(mb, md));
  }
  return best > threshold ? static_cast<uint8_t>(best - 1) : 0;
}

void ScoreLineScalar(const uint8_t* row, int x_begin, int x_end, const int ofs[16], int threshold, uint8_t* out) {
  for (int x = x_begin; x < x_end; ++x) out[x] = ScalarScore(row + x, ofs, threshold);
}

void SuppressLineScalar(const uint8_t* above, const uint8_t* centre, const uint8_t* below, int x_begin, int x_end,
                        int y, std::vector<FastCorner>* corners) {
  for (int x = x_begin; x < x_end; ++x) {
    const uint8_t c = centre[x];
    if (c == 0) continue;
    if (c > centre[x - 1] && c > centre[x + 1] && c > above[x - 1] && c > above[x] && c > above[x + 1] &&
        c > below[x - 1] && c > below[x] && c > below[x + 1]) {
      corners->push_back({x, y, c});
    }
  }
}

// COVIS_FAST9_SCALAR forces the scalar path so that a test can hold it to the reference on a SIMD machine.
#if CV_SIMD && !defined(COVIS_FAST9_SCALAR)
constexpr int kLanes = cv::v_uint8::nlanes;
static_assert(kLanes <= 32, "the NMS lane mask is 32 bits");

inline cv::v_uint8 MaxArcMin(const cv::v_uint8 d[16]) {
  cv::v_uint8 m2[16], m4[16];
  for (int k = 0; k < 16; ++k) m2[k] = cv::v_min(d[k], d[(k + 1) & 15]);
  for (int k = 0; k < 16; ++k) m4[k] = cv::v_min(m2[k], m2[(k + 2) & 15]);
  cv::v_uint8 best = cv::v_min(cv::v_min(m4[0], m4[4]), d[8]);
  for (int k = 1; k < 16; ++k) best = cv::v_max(best, cv::v_min(cv::v_min(m4[k], m4[(k + 4) & 15]), d[(k + 8) & 15]));
  return best;
}

// Scores kLanes pixels starting at p into out (which holds zeros on entry).
inline void ScoreBlock(const uint8_t* p, const int ofs[16], const cv::v_uint8& t, uint8_t* out) {
  const cv::v_uint8 v = cv::vx_load(p);
  const cv::v_uint8 hi = v + t;  // saturating: nothing is brighter than 255
  const cv::v_uint8 lo = v - t;  // saturating: nothing is darker than 0
  const cv::v_uint8 p0 = cv::vx_load(p + ofs[0]), p4 = cv::vx_load(p + ofs[4]);
  const cv::v_uint8 p8 = cv::vx_load(p + ofs[8]), p12 = cv::vx_load(p + ofs[12]);
  const cv::v_uint8 bright = ((p0 > hi) | (p8 > hi)) & ((p4 > hi) | (p12 > hi));
  const cv::v_uint8 dark = ((p0 < lo) | (p8 < lo)) & ((p4 < lo) | (p12 < lo));
  if (!cv::v_check_any(bright | dark)) return;

  cv::v_uint8 d[16];
  for (int k = 0; k < 16; ++k) d[k] = cv::vx_load(p + ofs[k]) - v;  // brighter by (saturated)
  const cv::v_uint8 best_bright = MaxArcMin(d);
  for (int k = 0; k < 16; ++k) d[k] = v - cv::vx_load(p + ofs[k]);  // darker by
  const cv::v_uint8 best = cv::v_max(best_bright, MaxArcMin(d));
  const cv::v_uint8 one = cv::vx_setall_u8(1);
  cv::v_store(out, (best - one) & (best > t));
}

void ScoreLine(const uint8_t* row, int cols, const int ofs[16], int threshold, uint8_t* out) {
  const int x_begin = 3, x_end = cols - 3;
  if (x_end - x_begin < kLanes) {
    ScoreLineScalar(row, x_begin, x_end, ofs, threshold, out);
    return;
  }
  const cv::v_uint8 t = cv::vx_setall_u8(static_cast<uint8_t>(threshold));
  int x = x_begin;
  for (; x + kLanes <= x_end; x += kLanes) ScoreBlock(row + x, ofs, t, out + x);
  // Last partial block: rescore an overlapping full block (idempotent; out there is either 0 or the same score).
  if (x < x_end) {
    std::memset(out + x_end - kLanes, 0, kLanes);
    ScoreBlock(row + x_end - kLanes, ofs, t, out + x_end - kLanes);
  }
}

inline void EmitMask(unsigned mask, int x0, int y, const uint8_t* centre, std::vector<FastCorner>* corners) {
  while (mask != 0) {
    const int i = __builtin_ctz(mask);
    corners->push_back({x0 + i, y, centre[x0 + i]});
    mask &= mask - 1;
  }
}

inline unsigned SuppressBlock(const uint8_t* above, const uint8_t* centre, const uint8_t* below, int x) {
  const cv::v_uint8 c = cv::vx_load(centre + x);
  if (!cv::v_check_any(c != cv::vx_setzero_u8())) return 0;
  const cv::v_uint8 keep = (c > cv::vx_load(centre + x - 1)) & (c > cv::vx_load(centre + x + 1)) &
                           (c > cv::vx_load(above + x - 1)) & (c > cv::vx_load(above + x)) &
                           (c > cv::vx_load(above + x + 1)) & (c > cv::vx_load(below + x - 1)) &
                           (c > cv::vx_load(below + x)) & (c > cv::vx_load(below + x + 1));
  return static_cast<unsigned>(cv::v_signmask(keep));
}

void SuppressLine(const uint8_t* above, const uint8_t* centre, const uint8_t* below, int cols, int y,
                  std::vector<FastCorner>* corners) {
  const int x_begin = 3, x_end = cols - 3;
  if (x_end - x_begin < kLanes) {
    SuppressLineScalar(above, centre, below, x_begin, x_end, y, corners);
    return;
  }
  int x = x_begin;
  for (; x + kLanes <= x_end; x += kLanes) EmitMask(SuppressBlock(above, centre, below, x), x, y, centre, corners);
  if (x < x_end) {
    const int x0 = x_end - kLanes;
    const unsigned done = (1u << (x - x0)) - 1;  // lanes below x were emitted by the previous block
    EmitMask(SuppressBlock(above, centre, below, x0) & ~done, x0, y, centre, corners);
  }
}
int Lanes() { return kLanes; }
#else
int Lanes() { return 1; }
void ScoreLine(const uint8_t* row, int cols, const int ofs[16], int threshold, uint8_t* out) {
  ScoreLineScalar(row, 3, cols - 3, ofs, threshold, out);
}
void SuppressLine(const uint8_t* above, const uint8_t* centre, const uint8_t* below, int cols, int y,
                  std::vector<FastCorner>* corners) {
  SuppressLineScalar(above, centre, below, 3, cols - 3, y, corners);
}
#endif

}  // namespace

int Fast9SimdLanes() { return Lanes(); }

std::vector<FastCorner> DetectFast9Simd(const cv::Mat& image, int threshold) {
  std::vector<FastCorner> corners;
  const int rows = image.rows, cols = image.cols;
  if (rows < 7 || cols < 7) return corners;
  const int step = static_cast<int>(image.step);
  int ofs[16];
  for (int k = 0; k < 16; ++k) ofs[k] = kRingDy[k] * step + kRingDx[k];

  // Ring of three score lines: the line being scored and the two above it (lines < 3 and >= rows-3 are 0).
  std::vector<uint8_t> buffer(3 * static_cast<size_t>(cols), 0);
  uint8_t* above = buffer.data();
  uint8_t* centre = above + cols;
  uint8_t* current = centre + cols;
  corners.reserve(static_cast<size_t>(rows) * cols / 128);
  for (int y = 3; y <= rows - 3; ++y) {
    std::memset(current, 0, cols);
    if (y <= rows - 4) ScoreLine(image.ptr<uint8_t>(y), cols, ofs, threshold, current);
    if (y >= 4) SuppressLine(above, centre, current, cols, y - 1, &corners);
    uint8_t* recycled = above;
    above = centre;
    centre = current;
    current = recycled;
  }
  return corners;
}

}  // namespace covis::internal
