#include "drivers/orb/orb_driver.h"

#include <time.h>

#include <cstring>

#include "regs/orb_level_regs.h"
#include "regs/orb_patch_regs.h"
#include "drivers/device/errors.h"
#include "sw/core/image_io.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/orb_records.h"
#include "sw/orb/orb_select.h"
#include "sw/orb/orientation.h"

namespace covis::drivers {

namespace lregs = covis::regs::orb_level;
namespace pregs = covis::regs::orb_patch;

namespace {

constexpr uint64_t kAlign = 8;  // every address and stride the IPs take is a multiple of one 64-bit beat

uint32_t RoundUp8(int v) { return static_cast<uint32_t>((v + 7) / 8 * 8); }

std::string SizeText(cv::Size s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

double ThreadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// ARM-side work between register accesses: its host CPU time is reported apart from the fabric cycles.
class ArmTimer {
 public:
  explicit ArmTimer(double* total) : total_(total), start_(ThreadCpuSeconds()) {}
  ~ArmTimer() { *total_ += ThreadCpuSeconds() - start_; }

 private:
  double* total_;
  double start_;
};

OrbIpMap LevelMap() {
  return OrbIpMap{"orb_level",
                  lregs::kId,
                  lregs::kIdValue,
                  lregs::kVersion,
                  lregs::kVersionMajor,
                  lregs::kStatus,
                  lregs::kCycles,
                  {{lregs::kStatusBadSize, "bad_size"},
                   {lregs::kStatusOverflow, "overflow: more corners than corner_capacity"},
                   {lregs::kStatusAxiError, "axi_error: a burst was answered SLVERR/DECERR"},
                   {lregs::kStatusBadAlign, "bad_align"}}};
}

OrbIpMap PatchMap() {
  return OrbIpMap{"orb_patch",
                  pregs::kId,
                  pregs::kIdValue,
                  pregs::kVersion,
                  pregs::kVersionMajor,
                  pregs::kStatus,
                  pregs::kCycles,
                  {{pregs::kStatusBadSize, "bad_size"},
                   {pregs::kStatusBadKeypoint, "bad_keypoint: a patch leaves the level"},
                   {pregs::kStatusAxiError, "axi_error: a burst was answered SLVERR/DECERR"},
                   {pregs::kStatusBadAlign, "bad_align"},
                   {pregs::kStatusBadMode, "bad_mode"}}};
}

uint32_t Bus32(const DmaBuffer& b) { return static_cast<uint32_t>(b.bus_address()); }

std::string Range(const DmaBuffer& b) {
  return "[" + OrbHex(b.bus_address()) + ", " + OrbHex(b.bus_address() + b.size()) + ")";
}

}  // namespace

void OrbDriverOptions::Check() const {
  if (level_device.empty() || patch_device.empty()) throw InputError("ORB driver: device names must not be empty");
  if (timeout.count() <= 0) throw InputError("ORB driver: timeout must be positive");
}

// Everything one frame size needs, allocated once and reused while the size (and level count / edge) stays.
struct OrbDriver::Buffers {
  cv::Size image;
  int nlevels = 0, edge = 0;
  struct Level {
    cv::Size size, next_size;
    uint32_t stride = 0, next_stride = 0;
    uint32_t corner_capacity = 0;
    std::unique_ptr<DmaBuffer> blur, corners, coefs;
  };
  std::vector<Level> levels;                       // the active levels
  std::vector<std::unique_ptr<DmaBuffer>> images;  // level k's pixels; k >= 1 is written by orb_level k-1
  std::unique_ptr<DmaBuffer> keypoints, records;   // orb_patch's list and its output, grown on demand
  size_t patch_capacity = 0;
};

OrbDriver::OrbDriver(Platform& platform, const OrbDriverOptions& options)
    : platform_(platform), options_(options), platform_name_(platform.name()) {
  options_.Check();
  level_ = std::make_unique<OrbIp>(platform_, options_.level_device, LevelMap());
  patch_ = std::make_unique<OrbIp>(platform_, options_.patch_device, PatchMap());
  max_width_ = level_->Read(lregs::kMaxWidth);
  max_height_ = level_->Read(lregs::kMaxHeight);
}

OrbDriver::~OrbDriver() = default;

void OrbDriver::SoftReset() {
  level_->Acknowledge();
  patch_->Acknowledge();
}

void OrbDriver::CheckBuffer(const DmaBuffer& buffer, size_t bytes, const std::string& what) const {
  const uint64_t address = buffer.bus_address();
  if (bytes > buffer.size()) {
    throw DeviceError("ORB " + what + ": " + std::to_string(bytes) + " bytes do not fit the " +
                      std::to_string(buffer.size()) + "-byte buffer at " + OrbHex(address));
  }
  if (address % kAlign != 0) {
    throw DeviceError("ORB " + what + " buffer at " + OrbHex(address) + " is not 8-byte aligned");
  }
  if (!platform_.dma_region().Contains(address, bytes)) {
    throw DeviceError("ORB " + what + " buffer " + OrbHex(address) + " + " + std::to_string(bytes) +
                      " bytes lies outside the DMA region " + OrbHex(platform_.dma_region().bus_base) + " + " +
                      std::to_string(platform_.dma_region().size));
  }
  if (address + bytes > (uint64_t{1} << 32)) {
    throw DeviceError("ORB " + what + " buffer " + OrbHex(address) + " + " + std::to_string(bytes) +
                      " bytes is beyond the IPs' 32-bit addresses");
  }
}

void OrbDriver::Prepare(const OrbFramePlan& plan) {
  if (buffers_ && buffers_->image == plan.image && buffers_->nlevels == plan.options.nlevels &&
      buffers_->edge == plan.options.edge_threshold) {
    return;
  }
  buffers_.reset();
  auto b = std::make_unique<Buffers>();
  b->image = plan.image;
  b->nlevels = plan.options.nlevels;
  b->edge = plan.options.edge_threshold;
  const int edge = plan.options.edge_threshold;
  for (int k = 0; k < plan.active_levels; ++k) {
    const OrbLevelPlan& lp = plan.levels[k];
    Buffers::Level level;
    level.size = lp.size;
    level.stride = RoundUp8(lp.size.width);
    const bool resize = k + 1 < plan.active_levels;
    level.next_size = resize ? lp.next_size : cv::Size();
    level.next_stride = resize ? RoundUp8(lp.next_size.width) : 0;
    // FAST's 3x3 suppression is strict, so no two corners touch: at most one in four of the edge-filtered pixels.
    const auto inner_w = static_cast<uint32_t>(lp.size.width - 2 * edge);
    const auto inner_h = static_cast<uint32_t>(lp.size.height - 2 * edge);
    level.corner_capacity = (inner_w + 1) / 2 * ((inner_h + 1) / 2);
    const size_t plane = static_cast<size_t>(level.stride) * lp.size.height;
    if (k == 0) {
      b->images.push_back(platform_.Allocate(plane, 64));
      CheckBuffer(*b->images[0], plane, "level 0");
    }
    level.blur = platform_.Allocate(plane, 64);
    CheckBuffer(*level.blur, plane, "level " + std::to_string(k) + " blur");
    const size_t corner_bytes = (static_cast<size_t>(level.corner_capacity) * 4 + 7) / 8 * 8;
    level.corners = platform_.Allocate(corner_bytes, 64);
    CheckBuffer(*level.corners, corner_bytes, "level " + std::to_string(k) + " corner");
    if (resize) {
      const size_t next_plane = static_cast<size_t>(level.next_stride) * lp.next_size.height;
      b->images.push_back(platform_.Allocate(next_plane, 64));
      CheckBuffer(*b->images.back(), next_plane, "level " + std::to_string(k + 1));
      const size_t coef_bytes = (lp.resize_coefs.size() * 4 + 7) / 8 * 8;
      level.coefs = platform_.Allocate(coef_bytes, 64);
      CheckBuffer(*level.coefs, coef_bytes, "level " + std::to_string(k) + " resize table");
      std::memset(level.coefs->data(), 0, coef_bytes);
      std::memcpy(level.coefs->data(), lp.resize_coefs.data(), lp.resize_coefs.size() * 4);
      level.coefs->SyncForDevice();
    }
    b->levels.push_back(std::move(level));
  }
  buffers_ = std::move(b);
}

void OrbDriver::EnsurePatchCapacity(size_t keypoints) {
  Buffers& b = *buffers_;
  if (keypoints <= b.patch_capacity) return;
  size_t capacity = std::max<size_t>(keypoints, 2 * b.patch_capacity);
  capacity = std::max<size_t>(capacity, 1024);
  b.keypoints.reset();
  b.records.reset();
  const size_t list_bytes = (capacity * 4 + 7) / 8 * 8;
  b.keypoints = platform_.Allocate(list_bytes, 64);
  CheckBuffer(*b.keypoints, list_bytes, "keypoint list");
  b.records = platform_.Allocate(capacity * pregs::kDescribeRecordBytes, 64);
  CheckBuffer(*b.records, capacity * pregs::kDescribeRecordBytes, "patch record");
  b.patch_capacity = capacity;
}

void OrbDriver::StartLevel(int k) {
  const Buffers::Level& l = buffers_->levels[k];
  level_->Write(lregs::kSrcAddr, Bus32(*buffers_->images[k]));
  level_->Write(lregs::kSrcStride, l.stride);
  level_->Write(lregs::kWidth, static_cast<uint32_t>(l.size.width));
  level_->Write(lregs::kHeight, static_cast<uint32_t>(l.size.height));
  level_->Write(lregs::kThreshold, static_cast<uint32_t>(fast_threshold_));
  level_->Write(lregs::kEdge, static_cast<uint32_t>(buffers_->edge));
  level_->Write(lregs::kCornerAddr, Bus32(*l.corners));
  level_->Write(lregs::kCornerCapacity, l.corner_capacity);
  level_->Write(lregs::kBlurAddr, Bus32(*l.blur));
  level_->Write(lregs::kBlurStride, l.stride);
  if (l.coefs) {
    level_->Write(lregs::kNextAddr, Bus32(*buffers_->images[k + 1]));
    level_->Write(lregs::kNextStride, l.next_stride);
    level_->Write(lregs::kNextWidth, static_cast<uint32_t>(l.next_size.width));
    level_->Write(lregs::kNextHeight, static_cast<uint32_t>(l.next_size.height));
    level_->Write(lregs::kCoefAddr, Bus32(*l.coefs));
  } else {
    level_->Write(lregs::kNextWidth, 0);
  }
  level_->Start();
}

void OrbDriver::WaitLevel(int k, std::vector<FastCorner>* corners) {
  const Buffers::Level& l = buffers_->levels[k];
  const std::string what = "level " + std::to_string(k) + " pass (" + SizeText(l.size) + ")";
  last_run_.levels[k].stream_cycles = level_->Wait(options_.timeout, what);
  try {
    level_->CheckStatus(0, what);
  } catch (const DeviceError& e) {
    // The IP reports a bus error by a bit; the addresses it used say which buffer to suspect.
    std::string ranges = "; the pass read " + Range(*buffers_->images[k]) + (l.coefs ? " and " + Range(*l.coefs) : "") +
                         ", wrote " + Range(*l.corners) + ", " + Range(*l.blur) +
                         (l.coefs ? ", " + Range(*buffers_->images[k + 1]) : "");
    throw DeviceError(e.what() + ranges);
  }
  const uint32_t count = level_->Read(lregs::kCornerCount);
  if (count > l.corner_capacity) {
    throw DeviceError(level_->where() + ": " + what + " reports " + std::to_string(count) +
                      " corners, more than a strict 3x3 suppression can leave (" +
                      std::to_string(l.corner_capacity) + ")");
  }
  ArmTimer arm(&last_run_.arm_seconds);
  l.corners->SyncForCpu();
  corners->resize(count);
  const uint8_t* p = l.corners->data();
  const int edge = buffers_->edge;
  for (uint32_t i = 0; i < count; ++i) {
    uint32_t record;
    std::memcpy(&record, p + 4 * static_cast<size_t>(i), 4);
    const FastCorner c = UnpackOrbCorner(record);
    const bool raster = i == 0 || c.y > (*corners)[i - 1].y || (c.y == (*corners)[i - 1].y && c.x > (*corners)[i - 1].x);
    if (c.x < edge || c.y < edge || c.x >= l.size.width - edge || c.y >= l.size.height - edge || !raster) {
      throw DeviceError(level_->where() + ": " + what + ": corner record " + std::to_string(i) + " at " +
                        OrbHex(l.corners->bus_address() + 4 * static_cast<uint64_t>(i)) + " (" + OrbHex(record) +
                        ": x " + std::to_string(c.x) + ", y " + std::to_string(c.y) +
                        ") is not inside the edge of the level in raster order");
    }
    (*corners)[i] = c;
  }
  last_run_.levels[k].corners = count;
}

void OrbDriver::RunPatch(int k, uint32_t mode, const std::vector<uint32_t>& records, size_t record_bytes,
                         std::vector<uint8_t>* out) {
  out->clear();
  if (records.empty()) return;  // kp_count 0 would finish at once: skip the round trip
  const Buffers::Level& l = buffers_->levels[k];
  Buffers& b = *buffers_;
  {
    ArmTimer arm(&last_run_.arm_seconds);
    EnsurePatchCapacity(records.size());
    std::memcpy(b.keypoints->data(), records.data(), records.size() * 4);
    b.keypoints->SyncForDevice();
  }
  patch_->Write(pregs::kMode, mode);
  patch_->Write(pregs::kLevelAddr, Bus32(*b.images[k]));
  patch_->Write(pregs::kLevelStride, l.stride);
  patch_->Write(pregs::kBlurAddr, Bus32(*l.blur));
  patch_->Write(pregs::kBlurStride, l.stride);
  patch_->Write(pregs::kWidth, static_cast<uint32_t>(l.size.width));
  patch_->Write(pregs::kHeight, static_cast<uint32_t>(l.size.height));
  patch_->Write(pregs::kKpAddr, Bus32(*b.keypoints));
  patch_->Write(pregs::kKpCount, static_cast<uint32_t>(records.size()));
  patch_->Write(pregs::kOutAddr, Bus32(*b.records));
  patch_->Start();
  const std::string what = std::string(mode == 0 ? "Harris" : "describe") + " pass of level " + std::to_string(k) +
                           " (" + std::to_string(records.size()) + " keypoints)";
  const uint32_t cycles = patch_->Wait(options_.timeout, what);
  (mode == 0 ? last_run_.levels[k].harris_cycles : last_run_.levels[k].describe_cycles) = cycles;
  try {
    patch_->CheckStatus(0, what);
  } catch (const DeviceError& e) {
    throw DeviceError(e.what() + std::string("; the pass read ") + Range(*b.keypoints) + ", " + Range(*b.images[k]) +
                      (mode == 1 ? ", " + Range(*l.blur) : "") + ", wrote " + Range(*b.records));
  }
  ArmTimer arm(&last_run_.arm_seconds);
  b.records->SyncForCpu();
  out->assign(b.records->data(), b.records->data() + records.size() * record_bytes);
}

OrbFeatures OrbDriver::Extract(const cv::Mat& gray, const cv::Mat& mask, const OrbOptions& options) {
  // Input errors first, exactly where the golden model has them.
  options.Check();
  CheckGray8(gray, "ORB input");
  if (!mask.empty()) {
    CheckGray8(mask, "ORB mask");
    if (mask.size() != gray.size()) {
      throw InputError("ORB mask is " + SizeText(mask.size()) + " but the image is " + SizeText(gray.size()));
    }
  }
  if (gray.cols > kOrbMaxLevelSide || gray.rows > kOrbMaxLevelSide ||
      static_cast<uint32_t>(gray.cols) > max_width_ || static_cast<uint32_t>(gray.rows) > max_height_) {
    // The golden model takes any size; the IPs' record fields and line buffers do not: software runs it.
    throw DeviceError(level_->where() + ": image " + SizeText(gray.size()) + " exceeds the IP's limits (MAX_WIDTH " +
                      std::to_string(max_width_) + ", MAX_HEIGHT " + std::to_string(max_height_) +
                      ", 12-bit record fields)");
  }
  last_run_ = OrbRunStats{};
  const auto wall_start = std::chrono::steady_clock::now();
  OrbFramePlan plan;
  std::vector<cv::Mat> masks;
  {
    ArmTimer arm(&last_run_.arm_seconds);
    plan = MakeOrbFramePlan(gray.size(), options);  // InputError for too many levels, as BuildOrbPyramid
    masks = BuildOrbMaskPyramid(mask, options);
    Prepare(plan);
  }
  fast_threshold_ = options.fast_threshold;
  const int active = plan.active_levels;
  last_run_.levels.resize(active);
  for (int k = 0; k < active; ++k) last_run_.levels[k].size = plan.levels[k].size;

  const auto counters_before = platform_.Counters();
  std::vector<OrbLevelOutput> outputs(active);
  if (active > 0) {
    {
      ArmTimer arm(&last_run_.arm_seconds);
      DmaBuffer& level0 = *buffers_->images[0];
      const uint32_t stride = buffers_->levels[0].stride;
      for (int y = 0; y < gray.rows; ++y) {
        std::memcpy(level0.data() + static_cast<size_t>(y) * stride, gray.ptr<uint8_t>(y), gray.cols);
        std::memset(level0.data() + static_cast<size_t>(y) * stride + gray.cols, 0, stride - gray.cols);
      }
      level0.SyncForDevice();
    }
    StartLevel(0);
    std::vector<FastCorner> corners;
    std::vector<uint8_t> bytes;
    std::vector<uint32_t> list;
    for (int k = 0; k < active; ++k) {
      WaitLevel(k, &corners);
      // Level k+1's pass overlaps everything below (ARM selection, both patch passes of level k).
      if (k + 1 < active) StartLevel(k + 1);
      const OrbLevelPlan& lp = plan.levels[k];
      OrbLevelRun& run = last_run_.levels[k];
      std::vector<FastCorner> candidates;
      {
        ArmTimer arm(&last_run_.arm_seconds);
        candidates = SelectOrbCandidates(corners, masks.empty() ? cv::Mat() : masks[k], lp.budget);
        list.resize(candidates.size());
        for (size_t i = 0; i < candidates.size(); ++i) {
          list[i] = PackOrbCorner(static_cast<uint32_t>(candidates[i].x), static_cast<uint32_t>(candidates[i].y),
                                  candidates[i].score);
        }
      }
      run.candidates = candidates.size();
      RunPatch(k, 0, list, pregs::kHarrisRecordBytes, &bytes);
      OrbLevelOutput& out = outputs[k];
      {
        ArmTimer arm(&last_run_.arm_seconds);
        std::vector<int64_t> harris(candidates.size());
        for (size_t i = 0; i < candidates.size(); ++i) {
          harris[i] = UnpackOrbHarrisRecord(bytes.data() + i * pregs::kHarrisRecordBytes);
        }
        out.keypoints = SelectOrbByHarris(k, candidates, harris, lp.budget);
        list.resize(out.keypoints.size());
        for (size_t i = 0; i < out.keypoints.size(); ++i) {
          list[i] = PackOrbCorner(static_cast<uint32_t>(out.keypoints[i].x), static_cast<uint32_t>(out.keypoints[i].y),
                                  out.keypoints[i].fast_score);
        }
      }
      run.keypoints = out.keypoints.size();
      RunPatch(k, 1, list, pregs::kDescribeRecordBytes, &bytes);
      ArmTimer arm(&last_run_.arm_seconds);
      out.described.resize(out.keypoints.size());
      for (size_t i = 0; i < out.keypoints.size(); ++i) {
        const uint64_t address = buffers_->records->bus_address() + i * pregs::kDescribeRecordBytes;
        OrbDescribeRecord r;
        try {
          r = UnpackOrbDescribeRecord(bytes.data() + i * pregs::kDescribeRecordBytes);
        } catch (const DeviceError& e) {
          throw DeviceError(patch_->where() + ": describe record " + std::to_string(i) + " of level " +
                            std::to_string(k) + " at " + OrbHex(address) + ": " + e.what());
        }
        // The bin is a pure function of the moments: a record where they disagree was not written correctly.
        if (std::abs(r.m10) > kOrbMomentBound || std::abs(r.m01) > kOrbMomentBound ||
            QuantizeOrbAngle(r.m10, r.m01) != r.angle_bin) {
          throw DeviceError(patch_->where() + ": describe record " + std::to_string(i) + " of level " +
                            std::to_string(k) + " at " + OrbHex(address) + " (m10 " + std::to_string(r.m10) +
                            ", m01 " + std::to_string(r.m01) + ", bin " + std::to_string(r.angle_bin) +
                            ") is not self-consistent");
        }
        out.described[i] = r;
      }
    }
  }
  OrbFeatures features;
  {
    ArmTimer arm(&last_run_.arm_seconds);
    features = AssembleOrbFeatures(outputs);
  }
  last_run_.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (const auto after = platform_.Counters(); after && counters_before) {
    last_run_.cycles = after->cycles - counters_before->cycles;
    last_run_.clock_hz = after->clock_hz;
    last_run_.wall_seconds = after->wall_seconds - counters_before->wall_seconds;
  }
  return features;
}

AccelRunStats OrbDriver::last_accel_run() const {
  AccelRunStats s;
  s.backend = platform_name_;
  s.fabric_cycles = last_run_.cycles;
  s.clock_hz = last_run_.clock_hz;
  for (size_t k = 0; k < last_run_.levels.size(); ++k) {
    const OrbLevelRun& l = last_run_.levels[k];
    const std::string name = "level" + std::to_string(k);
    s.phases.emplace_back(name + ".stream", l.stream_cycles);
    s.phases.emplace_back(name + ".harris", l.harris_cycles);
    s.phases.emplace_back(name + ".describe", l.describe_cycles);
  }
  return s;
}

}  // namespace covis::drivers
