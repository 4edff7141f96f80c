#include "hls/orb/orb_patch_accel.h"

#include "hls/orb/orb_angle.h"
#include "orb_brief_rom.h"  // generated at build time by orb_brief_rom_gen (see hls/orb/CMakeLists.txt)

// Theory of operation (docs/kernels/orb.md, "HLS kernels").
//
// Dataflow over the keypoint list: ReadKeypoints -> FetchPatches -> ComputeRecords -> WriteRecords. FetchPatches
// issues, per patch row, the 64-bit words that cover [x - R, x + R] (a fixed number of stream words per row: 2 for
// the 9x9 Harris patch, 5 for the 31x31 disc, 6 for the 37x37 blurred patch; words past the covered range are not
// read and travel as 0), so the compute stage has a fixed schedule and the next keypoint's fetch overlaps the
// current keypoint's arithmetic. The memory side is the bound: ~18 words per Harris keypoint, 377 per described
// keypoint, against 49 and 31 + 256 compute iterations.

namespace {

using Pixel = ap_uint<8>;

constexpr int kHarrisR = static_cast<int>(kOrbHarrisRadius);
constexpr int kMomentR = static_cast<int>(kOrbMomentRadius);
constexpr int kBriefR = static_cast<int>(kOrbBriefRadius);
constexpr int kHarrisSide = 2 * kHarrisR + 1;  // 9
constexpr int kDiscSide = 2 * kMomentR + 1;    // 31
constexpr int kBriefSide = 2 * kBriefR + 1;    // 37
// 64-bit words a row of `side` bytes spans at the worst byte offset (7): Harris 2, disc 5, BRIEF 6.
constexpr int kHarrisWords = (kHarrisSide + 6) / 8 + 1;
constexpr int kDiscWords = (kDiscSide + 6) / 8 + 1;
constexpr int kBriefWords = (kBriefSide + 6) / 8 + 1;

// cv::ORB's disc: half-width of row |v| of the 31x31 patch.
constexpr int kUmax[16] = {15, 15, 15, 15, 14, 14, 14, 13, 13, 12, 11, 10, 9, 8, 6, 3};
struct KeypointJob {
  ap_uint<12> x;
  ap_uint<12> y;
  ap_uint<1> inside;
};

inline Pixel WordByte(const ap_uint<64>& word, unsigned byte) {
#pragma HLS INLINE
  return Pixel(static_cast<unsigned>(word.range(8 * byte + 7, 8 * byte)));
}

inline int SignExtend6(unsigned v) {
#pragma HLS INLINE
  return (v & 32u) ? static_cast<int>(v) - 64 : static_cast<int>(v);
}

void ReadKeypoints(const ap_uint<64>* kp, unsigned count, hls::stream<ap_uint<32>>& out) {
  ap_uint<64> pair = 0;
records:
  for (unsigned i = 0; i < count; ++i) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 4096
    if ((i & 1u) == 0) pair = kp[i >> 1];
    out.write(ap_uint<32>((i & 1u) ? pair.range(63, 32) : pair.range(31, 0)));
  }
}

// Words covering [x - radius, x + radius] of `rows` rows centred on y, `per_row` stream words per row.
void FetchRows(const ap_uint<64>* mem, unsigned stride_words, unsigned x, unsigned y, unsigned radius, int rows,
               int per_row, hls::stream<ap_uint<64>>& out) {
#pragma HLS INLINE
  const unsigned first = (x - radius) >> 3;
  const unsigned last = (x + radius) >> 3;
fetch_rows:
  for (int r = 0; r < rows; ++r) {
#pragma HLS LOOP_TRIPCOUNT min = 9 max = 37
  fetch_words:
    for (int j = 0; j < per_row; ++j) {
#pragma HLS PIPELINE II = 1
      const unsigned row = y - radius + r;
      const unsigned at = first + j;
      out.write(at <= last ? mem[row * stride_words + at] : ap_uint<64>(0));
    }
  }
}

void FetchPatches(hls::stream<ap_uint<32>>& records, unsigned count, unsigned mode, const ap_uint<64>* level,
                  unsigned level_words, const ap_uint<64>* blur, unsigned blur_words, unsigned w, unsigned h,
                  hls::stream<KeypointJob>& jobs, hls::stream<ap_uint<64>>& words) {
keypoints:
  for (unsigned i = 0; i < count; ++i) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 4096
    const unsigned record = records.read().to_uint();
    KeypointJob job;
    job.x = OrbCornerX(record);
    job.y = OrbCornerY(record);
    const unsigned x = job.x.to_uint();
    const unsigned y = job.y.to_uint();
    const bool inside = OrbPatchKeypointInside(mode, x, y, w, h);
    job.inside = inside ? 1 : 0;
    jobs.write(job);
    if (!inside) continue;
    if (mode == kOrbPatchModeHarris) {
      FetchRows(level, level_words, x, y, kOrbHarrisRadius, kHarrisSide, kHarrisWords, words);
    } else {
      FetchRows(level, level_words, x, y, kOrbMomentRadius, kDiscSide, kDiscWords, words);
      FetchRows(blur, blur_words, x, y, kOrbBriefRadius, kBriefSide, kBriefWords, words);
    }
  }
}

// 25(ab - c^2) - (a + b)^2 over the 7x7 window of 3x3 Sobel gradients (HarrisScore in sw/orb/harris_score.h).
long long HarrisRecord(hls::stream<ap_uint<64>>& words, unsigned x) {
  Pixel p[kHarrisSide][kHarrisWords * 8];
#pragma HLS ARRAY_PARTITION variable = p complete dim = 0
harris_load:
  for (int r = 0; r < kHarrisSide; ++r) {
    for (int j = 0; j < kHarrisWords; ++j) {
#pragma HLS PIPELINE II = 1
      const ap_uint<64> word = words.read();
      for (int b = 0; b < 8; ++b) {
#pragma HLS UNROLL
        p[r][8 * j + b] = WordByte(word, b);
      }
    }
  }
  const int o = static_cast<int>((x - kOrbHarrisRadius) & 7u) + kHarrisR;  // byte of column x in a patch row
  int a = 0, b = 0, c = 0;  // 49 * 1020^2 < 2^26
harris_window:
  for (int dy = -3; dy <= 3; ++dy) {
    for (int dx = -3; dx <= 3; ++dx) {
#pragma HLS PIPELINE II = 1
      const int r = dy + kHarrisR;
      const int q = o + dx;
      const int ix = (p[r][q + 1].to_int() - p[r][q - 1].to_int()) * 2 + (p[r - 1][q + 1].to_int() - p[r - 1][q - 1].to_int()) +
                     (p[r + 1][q + 1].to_int() - p[r + 1][q - 1].to_int());
      const int iy = (p[r + 1][q].to_int() - p[r - 1][q].to_int()) * 2 + (p[r + 1][q - 1].to_int() - p[r - 1][q - 1].to_int()) +
                     (p[r + 1][q + 1].to_int() - p[r - 1][q + 1].to_int());
      a += ix * ix;
      b += iy * iy;
      c += ix * iy;
    }
  }
  const long long la = a, lb = b, lc = c;
  return 25 * (la * lb - lc * lc) - (la + lb) * (la + lb);
}

void DescribeRecord(hls::stream<ap_uint<64>>& words, unsigned x, ap_uint<64> record[kOrbDescribeRecordWords]) {
  // Moments: one disc row per iteration, the row's 5 words side by side.
  ap_uint<64> disc[kDiscSide][kDiscWords];
#pragma HLS ARRAY_PARTITION variable = disc complete dim = 2
disc_load:
  for (int r = 0; r < kDiscSide; ++r) {
    for (int j = 0; j < kDiscWords; ++j) {
#pragma HLS PIPELINE II = 1
      disc[r][j] = words.read();
    }
  }
  ap_uint<64> patch[kBriefSide][kBriefWords];  // a dual-port RAM: two test samples per cycle
#pragma HLS BIND_STORAGE variable = patch type = ram_t2p impl = bram
brief_load:
  for (int r = 0; r < kBriefSide; ++r) {
    for (int j = 0; j < kBriefWords; ++j) {
#pragma HLS PIPELINE II = 1
      patch[r][j] = words.read();
    }
  }

  const unsigned od = (x - kOrbMomentRadius) & 7u;  // byte of column x - 15 in a disc row
  int m10 = 0, m01 = 0;
moments:
  for (int r = 0; r < kDiscSide; ++r) {
#pragma HLS PIPELINE II = 1
    const int v = r - kMomentR;
    const int reach = kUmax[v < 0 ? -v : v];
    int row_sum = 0, row_moment = 0;
    for (int u = -kMomentR; u <= kMomentR; ++u) {
#pragma HLS UNROLL
      const unsigned byte = od + kMomentR + u;
      const int value = WordByte(disc[r][byte >> 3], byte & 7u).to_int();
      if (u >= -reach && u <= reach) {
        row_sum += value;
        row_moment += u * value;
      }
    }
    m10 += row_moment;
    m01 += v * row_sum;
  }
  const unsigned bin = OrbAngleBin(m10, m01);

  const unsigned ob = (x - kOrbBriefRadius) & 7u;  // byte of column x - 18 in a patch row
  ap_uint<64> desc[4];
#pragma HLS ARRAY_PARTITION variable = desc complete
tests:
  for (unsigned i = 0; i < kOrbKernelTests; ++i) {
#pragma HLS PIPELINE II = 1
    const unsigned e = kOrbBriefRom[bin * kOrbKernelTests + i];
    const int dx1 = SignExtend6(e & 63u), dy1 = SignExtend6((e >> 6) & 63u);
    const int dx2 = SignExtend6((e >> 12) & 63u), dy2 = SignExtend6((e >> 18) & 63u);
    const unsigned b1 = ob + kBriefR + dx1, b2 = ob + kBriefR + dx2;
    const Pixel p1 = WordByte(patch[kBriefR + dy1][b1 >> 3], b1 & 7u);
    const Pixel p2 = WordByte(patch[kBriefR + dy2][b2 >> 3], b2 & 7u);
    desc[i >> 6][i & 63u] = p1 < p2;  // bit j of byte k = test 8k + j: little-endian bit i of the 256
  }
  record[0] = ap_uint<64>(static_cast<unsigned long long>(static_cast<unsigned>(m10)) |
                          (static_cast<unsigned long long>(static_cast<unsigned>(m01)) << 32));
  record[1] = ap_uint<64>(bin);
  for (int k = 0; k < 4; ++k) {
#pragma HLS UNROLL
    record[2 + k] = desc[k];
  }
}

void ComputeRecords(hls::stream<KeypointJob>& jobs, hls::stream<ap_uint<64>>& words, unsigned count, unsigned mode,
                    hls::stream<ap_uint<64>>& out, unsigned* bad, unsigned* work) {
  unsigned any_bad = 0;
  unsigned loops = 0;
keypoints:
  for (unsigned i = 0; i < count; ++i) {
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 4096
    const KeypointJob job = jobs.read();
    const unsigned x = job.x.to_uint();
    if (mode == kOrbPatchModeHarris) {
      long long harris = 0;
      if (job.inside) {
        harris = HarrisRecord(words, x);
      } else {
        any_bad = 1;
      }
      out.write(ap_uint<64>(static_cast<unsigned long long>(harris)));
      // fetch 9 x 2 words vs 49 window steps: the window is longer
      loops += job.inside ? 49 : 1;
    } else {
      ap_uint<64> record[kOrbDescribeRecordWords];
#pragma HLS ARRAY_PARTITION variable = record complete
      for (unsigned k = 0; k < kOrbDescribeRecordWords; ++k) record[k] = 0;
      if (job.inside) {
        DescribeRecord(words, x, record);
      } else {
        any_bad = 1;
      }
      for (unsigned k = 0; k < kOrbDescribeRecordWords; ++k) {
#pragma HLS PIPELINE II = 1
        out.write(record[k]);
      }
      // fetch 31 x 5 + 37 x 6 = 377 words vs 31 + 256 compute steps: the fetch is longer
      loops += job.inside ? kDiscSide * kDiscWords + kBriefSide * kBriefWords : kOrbDescribeRecordWords;
    }
  }
  *bad = any_bad;
  *work = loops;
}

void WriteRecords(hls::stream<ap_uint<64>>& in, ap_uint<64>* out, unsigned words) {
records:
  for (unsigned i = 0; i < words; ++i) {
#pragma HLS PIPELINE II = 1
#pragma HLS LOOP_TRIPCOUNT min = 1 max = 24576
    out[i] = in.read();
  }
}

void RunPatches(unsigned mode, const ap_uint<64>* level, unsigned level_words, const ap_uint<64>* blur,
                unsigned blur_words, unsigned w, unsigned h, const ap_uint<64>* kp, unsigned count, ap_uint<64>* out,
                unsigned* bad, unsigned* work) {
#pragma HLS DATAFLOW
  hls::stream<ap_uint<32>> records("records");
  hls::stream<KeypointJob> jobs("jobs");
  hls::stream<ap_uint<64>> words("patch_words");
  hls::stream<ap_uint<64>> results("result_words");
#pragma HLS STREAM variable = records depth = 16
#pragma HLS STREAM variable = jobs depth = 4
#pragma HLS STREAM variable = words depth = 512
#pragma HLS STREAM variable = results depth = 16
  const unsigned per_record = mode == kOrbPatchModeHarris ? kOrbHarrisRecordWords : kOrbDescribeRecordWords;
  ReadKeypoints(kp, count, records);
  FetchPatches(records, count, mode, level, level_words, blur, blur_words, w, h, jobs, words);
  ComputeRecords(jobs, words, count, mode, results, bad, work);
  WriteRecords(results, out, count * per_record);
}

}  // namespace

void orb_patch_accel(ap_uint<32> mode, const ap_uint<64>* level, ap_uint<32> level_stride, const ap_uint<64>* blur,
                     ap_uint<32> blur_stride, ap_uint<32> width, ap_uint<32> height, const ap_uint<64>* kp,
                     ap_uint<32> kp_count, ap_uint<64>* out, ap_uint<32>& status, ap_uint<32>& cycles) {
  // One 64-bit AXI4 master for all four buffers (the contract: one master per IP).
#pragma HLS INTERFACE mode = m_axi port = level bundle = gmem offset = slave max_read_burst_length = 16 max_write_burst_length = 16 depth = 524288
#pragma HLS INTERFACE mode = m_axi port = blur bundle = gmem offset = slave depth = 524288
#pragma HLS INTERFACE mode = m_axi port = kp bundle = gmem offset = slave depth = 2048
#pragma HLS INTERFACE mode = m_axi port = out bundle = gmem offset = slave depth = 24576
#pragma HLS INTERFACE mode = s_axilite port = mode bundle = control
#pragma HLS INTERFACE mode = s_axilite port = level bundle = control
#pragma HLS INTERFACE mode = s_axilite port = level_stride bundle = control
#pragma HLS INTERFACE mode = s_axilite port = blur bundle = control
#pragma HLS INTERFACE mode = s_axilite port = blur_stride bundle = control
#pragma HLS INTERFACE mode = s_axilite port = width bundle = control
#pragma HLS INTERFACE mode = s_axilite port = height bundle = control
#pragma HLS INTERFACE mode = s_axilite port = kp bundle = control
#pragma HLS INTERFACE mode = s_axilite port = kp_count bundle = control
#pragma HLS INTERFACE mode = s_axilite port = out bundle = control
#pragma HLS INTERFACE mode = s_axilite port = status bundle = control
#pragma HLS INTERFACE mode = s_axilite port = cycles bundle = control
#pragma HLS INTERFACE mode = s_axilite port = return bundle = control

  cycles = 0;
  const unsigned m = mode.to_uint();
  const unsigned param_status =
      OrbPatchParamStatus(m, level_stride.to_uint(), blur_stride.to_uint(), width.to_uint(), height.to_uint());
  if (param_status != 0) {
    status = param_status;
    return;
  }
  const unsigned count = kp_count.to_uint();
  if (count == 0) {
    status = 0;
    return;
  }
  unsigned bad = 0, work = 0;
  RunPatches(m, level, level_stride.to_uint() / 8, blur, blur_stride.to_uint() / 8, width.to_uint(), height.to_uint(),
             kp, count, out, &bad, &work);
  status = bad ? kOrbPatchStatusBadKeypoint : 0u;
  cycles = work;
}
