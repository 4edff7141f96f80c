#include "drivers/orb/orb_driver.h"

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "drivers/device/errors.h"
#include "drivers/device/hex.h"
#include "regs/orb_level_regs.h"
#include "regs/orb_patch_regs.h"

namespace covis::drivers {

namespace lregs = covis::regs::orb_level;
namespace pregs = covis::regs::orb_patch;

std::string OrbLevelAccelCompatible() { return "covis,orb-level-accel-" + std::to_string(lregs::kVersionMajor); }
std::string OrbPatchAccelCompatible() { return "covis,orb-patch-accel-" + std::to_string(pregs::kVersionMajor); }

namespace {

constexpr uint64_t kAlign = 8;  // every address and stride the IPs take is a multiple of one 64-bit beat

// For the IPs' 32-bit fields and for buffer sizes alike (size_t is 32 bits on armhf, 64 on x86-64).
template <typename Unsigned>
Unsigned RoundUp8(Unsigned v) {
  static_assert(std::is_unsigned_v<Unsigned>);
  return (v + 7) / 8 * 8;
}

std::string SizeText(uint32_t width, uint32_t height) { return std::to_string(width) + "x" + std::to_string(height); }

OrbIpMap LevelMap() {
  return OrbIpMap{"orb_level",
                  lregs::kId,
                  lregs::kIdValue,
                  lregs::kVersion,
                  lregs::kVersionMajor,
                  OrbLevelAccelCompatible(),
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
                  OrbPatchAccelCompatible(),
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
  return "[" + Hex(b.bus_address()) + ", " + Hex(b.bus_address() + b.size()) + ")";
}

// FAST's 3x3 suppression is strict, so no two corners touch: at most one in four of the edge-filtered pixels.
uint32_t CornerCapacity(const OrbLevelShape& level, uint32_t edge) {
  const uint32_t inner_w = level.width > 2 * edge ? level.width - 2 * edge : 0;
  const uint32_t inner_h = level.height > 2 * edge ? level.height - 2 * edge : 0;
  return (inner_w + 1) / 2 * ((inner_h + 1) / 2);
}

}  // namespace

void OrbDriverOptions::Check() const {
  if (level_device.empty() || patch_device.empty()) throw InputError("ORB driver: device names must not be empty");
  if (timeout.count() <= 0) throw InputError("ORB driver: timeout must be positive");
}

// Everything one frame shape needs, allocated once and reused while the shape stays.
struct OrbDriver::Buffers {
  OrbFrameShape shape;
  struct Level {
    uint32_t stride = 0, next_stride = 0;
    uint32_t corner_capacity = 0;
    std::unique_ptr<DmaBuffer> blur, corners, coefs;
  };
  std::vector<Level> levels;
  std::vector<std::unique_ptr<DmaBuffer>> images;  // level k's pixels; k >= 1 is written by orb_level k-1
  std::unique_ptr<DmaBuffer> keypoints, records;   // orb_patch's list and its output, grown on demand
  size_t patch_capacity = 0;
};

OrbDriver::OrbDriver(Platform& platform, const OrbDriverOptions& options) : platform_(platform), options_(options) {
  options_.Check();
  level_ = std::make_unique<OrbIp>(platform_, options_.level_device, LevelMap());
  patch_ = std::make_unique<OrbIp>(platform_, options_.patch_device, PatchMap());
  max_width_ = level_->Parameter(lregs::kMaxWidth, "covis,max-width", "MAX_WIDTH");
  max_height_ = level_->Parameter(lregs::kMaxHeight, "covis,max-height", "MAX_HEIGHT");
}

OrbDriver::~OrbDriver() = default;

void OrbDriver::SoftReset() {
  level_->Acknowledge();
  patch_->Acknowledge();
}

void OrbDriver::CheckImageSize(uint32_t width, uint32_t height) const {
  if (width > kOrbMaxLevelSide || height > kOrbMaxLevelSide || width > max_width_ || height > max_height_) {
    throw DeviceError(level_->where() + ": image " + SizeText(width, height) + " exceeds the IP's limits (MAX_WIDTH " +
                      std::to_string(max_width_) + ", MAX_HEIGHT " + std::to_string(max_height_) +
                      ", 12-bit record fields)");
  }
}

void OrbDriver::CheckBuffer(const DmaBuffer& buffer, size_t bytes, const std::string& what) const {
  const uint64_t address = buffer.bus_address();
  if (bytes > buffer.size()) {
    throw DeviceError("ORB " + what + ": " + std::to_string(bytes) + " bytes do not fit the " +
                      std::to_string(buffer.size()) + "-byte buffer at " + Hex(address));
  }
  if (address % kAlign != 0) {
    throw DeviceError("ORB " + what + " buffer at " + Hex(address) + " is not 8-byte aligned");
  }
  if (!platform_.dma_region().Contains(address, bytes)) {
    throw DeviceError("ORB " + what + " buffer " + Hex(address) + " + " + std::to_string(bytes) +
                      " bytes lies outside the DMA region " + Hex(platform_.dma_region().bus_base) + " + " +
                      std::to_string(platform_.dma_region().size));
  }
  if (address + bytes > (uint64_t{1} << 32)) {
    throw DeviceError("ORB " + what + " buffer " + Hex(address) + " + " + std::to_string(bytes) +
                      " bytes is beyond the IPs' 32-bit addresses");
  }
}

void OrbDriver::Prepare(const OrbFrameShape& shape) {
  if (buffers_ && buffers_->shape == shape) return;
  buffers_.reset();
  auto b = std::make_unique<Buffers>();
  b->shape = shape;
  for (size_t k = 0; k < shape.levels.size(); ++k) {
    const OrbLevelShape& ls = shape.levels[k];
    const std::string name = "level " + std::to_string(k);
    Buffers::Level level;
    level.stride = RoundUp8(ls.width);
    const bool resize = ls.next_width != 0;
    level.next_stride = resize ? RoundUp8(ls.next_width) : 0;
    level.corner_capacity = CornerCapacity(ls, shape.edge);
    const size_t plane = static_cast<size_t>(level.stride) * ls.height;
    if (k == 0) {
      b->images.push_back(platform_.Allocate(plane, 64));
      CheckBuffer(*b->images[0], plane, "level 0");
    }
    level.blur = platform_.Allocate(plane, 64);
    CheckBuffer(*level.blur, plane, name + " blur");
    const size_t corner_bytes = std::max<size_t>(RoundUp8(level.corner_capacity * kOrbCornerRecordBytes), 8);
    level.corners = platform_.Allocate(corner_bytes, 64);
    CheckBuffer(*level.corners, corner_bytes, name + " corner");
    if (resize) {
      const size_t next_plane = static_cast<size_t>(level.next_stride) * ls.next_height;
      b->images.push_back(platform_.Allocate(next_plane, 64));
      CheckBuffer(*b->images.back(), next_plane, "level " + std::to_string(k + 1));
      const size_t coef_bytes = RoundUp8(ls.coef_words.size() * kOrbCoefWordBytes);
      level.coefs = platform_.Allocate(coef_bytes, 64);
      CheckBuffer(*level.coefs, coef_bytes, name + " resize table");
      std::memset(level.coefs->data(), 0, coef_bytes);
      std::memcpy(level.coefs->data(), ls.coef_words.data(), ls.coef_words.size() * kOrbCoefWordBytes);
      level.coefs->SyncForDevice();
    }
    b->levels.push_back(std::move(level));
  }
  buffers_ = std::move(b);
}

void OrbDriver::LoadImage(const uint8_t* pixels, size_t step) {
  const OrbLevelShape& ls = buffers_->shape.levels.at(0);
  DmaBuffer& level0 = *buffers_->images[0];
  const uint32_t stride = buffers_->levels[0].stride;
  for (uint32_t y = 0; y < ls.height; ++y) {
    uint8_t* row = level0.data() + static_cast<size_t>(y) * stride;
    std::memcpy(row, pixels + y * step, ls.width);
    std::memset(row + ls.width, 0, stride - ls.width);
  }
  level0.SyncForDevice();
}

void OrbDriver::EnsurePatchCapacity(size_t keypoints) {
  Buffers& b = *buffers_;
  if (keypoints <= b.patch_capacity) return;
  size_t capacity = std::max<size_t>(keypoints, 2 * b.patch_capacity);
  capacity = std::max<size_t>(capacity, 1024);
  b.keypoints.reset();
  b.records.reset();
  const size_t list_bytes = RoundUp8(capacity * kOrbCornerRecordBytes);
  b.keypoints = platform_.Allocate(list_bytes, 64);
  CheckBuffer(*b.keypoints, list_bytes, "keypoint list");
  b.records = platform_.Allocate(capacity * kOrbDescribeRecordBytes, 64);
  CheckBuffer(*b.records, capacity * kOrbDescribeRecordBytes, "patch record");
  b.patch_capacity = capacity;
}

void OrbDriver::StartLevel(int k, uint32_t threshold) {
  const OrbLevelShape& ls = buffers_->shape.levels.at(k);
  const Buffers::Level& l = buffers_->levels[k];
  level_->Write(lregs::kSrcAddr, Bus32(*buffers_->images[k]));
  level_->Write(lregs::kSrcStride, l.stride);
  level_->Write(lregs::kWidth, ls.width);
  level_->Write(lregs::kHeight, ls.height);
  level_->Write(lregs::kThreshold, threshold);
  level_->Write(lregs::kEdge, buffers_->shape.edge);
  level_->Write(lregs::kCornerAddr, Bus32(*l.corners));
  level_->Write(lregs::kCornerCapacity, l.corner_capacity);
  level_->Write(lregs::kBlurAddr, Bus32(*l.blur));
  level_->Write(lregs::kBlurStride, l.stride);
  if (l.coefs) {
    level_->Write(lregs::kNextAddr, Bus32(*buffers_->images[k + 1]));
    level_->Write(lregs::kNextStride, l.next_stride);
    level_->Write(lregs::kNextWidth, ls.next_width);
    level_->Write(lregs::kNextHeight, ls.next_height);
    level_->Write(lregs::kCoefAddr, Bus32(*l.coefs));
  } else {
    level_->Write(lregs::kNextWidth, 0);
  }
  level_->Start();
}

OrbLevelPass OrbDriver::WaitLevel(int k) {
  const OrbLevelShape& ls = buffers_->shape.levels.at(k);
  const Buffers::Level& l = buffers_->levels[k];
  const std::string what = "level " + std::to_string(k) + " pass (" + SizeText(ls.width, ls.height) + ")";
  OrbLevelPass pass;
  pass.cycles = level_->Wait(options_.timeout, what);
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
  l.corners->SyncForCpu();
  std::vector<uint32_t> words(count);
  if (count > 0) std::memcpy(words.data(), l.corners->data(), count * kOrbCornerRecordBytes);
  pass.corners = UnpackOrbCorners(words.data(), words.size());
  const size_t bad = FirstMisplacedOrbCorner(pass.corners, ls.width, ls.height, buffers_->shape.edge);
  if (bad < pass.corners.size()) {
    const OrbCornerRecord& c = pass.corners[bad];
    throw DeviceError(level_->where() + ": " + what + ": corner record " + std::to_string(bad) + " at " +
                      Hex(l.corners->bus_address() + kOrbCornerRecordBytes * bad) + " (" + Hex(words[bad]) +
                      ": x " + std::to_string(c.x) + ", y " + std::to_string(c.y) +
                      ") is not inside the edge of the level in raster order");
  }
  return pass;
}

const std::vector<uint8_t>& OrbDriver::RunPatch(int k, uint32_t mode, const std::vector<OrbCornerRecord>& keypoints,
                                                uint32_t* cycles) {
  patch_out_.clear();
  *cycles = 0;
  if (keypoints.empty()) return patch_out_;  // kp_count 0 would finish at once: skip the round trip
  const OrbLevelShape& ls = buffers_->shape.levels.at(k);
  const Buffers::Level& l = buffers_->levels[k];
  Buffers& b = *buffers_;
  EnsurePatchCapacity(keypoints.size());
  const std::vector<uint32_t> list = PackOrbCorners(keypoints);
  std::memcpy(b.keypoints->data(), list.data(), list.size() * kOrbCornerRecordBytes);
  b.keypoints->SyncForDevice();
  patch_->Write(pregs::kMode, mode);
  patch_->Write(pregs::kLevelAddr, Bus32(*b.images[k]));
  patch_->Write(pregs::kLevelStride, l.stride);
  patch_->Write(pregs::kBlurAddr, Bus32(*l.blur));
  patch_->Write(pregs::kBlurStride, l.stride);
  patch_->Write(pregs::kWidth, ls.width);
  patch_->Write(pregs::kHeight, ls.height);
  patch_->Write(pregs::kKpAddr, Bus32(*b.keypoints));
  patch_->Write(pregs::kKpCount, static_cast<uint32_t>(keypoints.size()));
  patch_->Write(pregs::kOutAddr, Bus32(*b.records));
  patch_->Start();
  const std::string what = std::string(mode == 0 ? "Harris" : "describe") + " pass of level " + std::to_string(k) +
                           " (" + std::to_string(keypoints.size()) + " keypoints)";
  *cycles = patch_->Wait(options_.timeout, what);
  try {
    patch_->CheckStatus(0, what);
  } catch (const DeviceError& e) {
    throw DeviceError(e.what() + std::string("; the pass read ") + Range(*b.keypoints) + ", " + Range(*b.images[k]) +
                      (mode == 1 ? ", " + Range(*l.blur) : "") + ", wrote " + Range(*b.records));
  }
  b.records->SyncForCpu();
  const size_t record_bytes = mode == 0 ? kOrbHarrisRecordBytes : kOrbDescribeRecordBytes;
  patch_out_.assign(b.records->data(), b.records->data() + keypoints.size() * record_bytes);
  return patch_out_;
}

OrbHarrisPass OrbDriver::RunHarris(int k, const std::vector<OrbCornerRecord>& keypoints) {
  OrbHarrisPass pass;
  const std::vector<uint8_t>& bytes = RunPatch(k, 0, keypoints, &pass.cycles);
  pass.scores.resize(keypoints.size());
  for (size_t i = 0; i < keypoints.size(); ++i) {
    pass.scores[i] = UnpackOrbHarrisRecord(bytes.data() + i * kOrbHarrisRecordBytes);
  }
  return pass;
}

OrbDescribePass OrbDriver::RunDescribe(int k, const std::vector<OrbCornerRecord>& keypoints) {
  OrbDescribePass pass;
  const std::vector<uint8_t>& bytes = RunPatch(k, 1, keypoints, &pass.cycles);
  pass.records.resize(keypoints.size());
  for (size_t i = 0; i < keypoints.size(); ++i) {
    try {
      pass.records[i] = UnpackOrbDescribeRecord(bytes.data() + i * kOrbDescribeRecordBytes);
    } catch (const DeviceError& e) {
      throw DeviceError(DescribeRecordPlace(k, i) + ": " + e.what());
    }
  }
  return pass;
}

std::string OrbDriver::DescribeRecordPlace(int k, size_t i) const {
  const uint64_t base = buffers_ && buffers_->records ? buffers_->records->bus_address() : 0;
  const uint64_t address = base + i * kOrbDescribeRecordBytes;
  return patch_->where() + ": describe record " + std::to_string(i) + " of level " + std::to_string(k) + " at " +
         Hex(address);
}

}  // namespace covis::drivers
