#include "tests/unit/orb_driver/fake_orb_platform.h"

#include <cstring>

#include <opencv2/core.hpp>

#include "drivers/orb/orb_driver.h"
#include "drivers/orb/orb_records.h"
#include "regs/orb_level_regs.h"
#include "regs/orb_patch_regs.h"
#include "sw/core/error.h"
#include "sw/fast/fast9.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/harris_score.h"
#include "sw/orb/orb_frame_plan.h"
#include "sw/orb/orientation.h"
#include "sw/orb/steered_brief.h"

namespace covis::test {

namespace lregs = covis::regs::orb_level;
namespace pregs = covis::regs::orb_patch;
using drivers::DeviceInfo;
using drivers::OrbCornerRecord;

uint8_t* FakeDdr::At(uint64_t address, size_t length) {
  if (address < base || length > bytes.size() || address - base > bytes.size() - length) {
    throw DeviceError("fake DDR: access " + std::to_string(address) + " + " + std::to_string(length) +
                      " outside the memory");
  }
  return bytes.data() + (address - base);
}

namespace {

uint32_t Arg(const std::map<uint32_t, uint32_t>& args, uint32_t offset) {
  auto it = args.find(offset);
  return it == args.end() ? 0 : it->second;
}

cv::Mat ReadPlane(FakeDdr& ddr, uint32_t address, uint32_t stride, uint32_t width, uint32_t height) {
  cv::Mat m(static_cast<int>(height), static_cast<int>(width), CV_8UC1);
  for (uint32_t y = 0; y < height; ++y) std::memcpy(m.ptr(static_cast<int>(y)), ddr.At(address + uint64_t{y} * stride, width), width);
  return m;
}

void WritePlane(FakeDdr& ddr, uint32_t address, uint32_t stride, const cv::Mat& m) {
  for (int y = 0; y < m.rows; ++y) std::memcpy(ddr.At(address + uint64_t(y) * stride, m.cols), m.ptr(y), m.cols);
}

bool Misaligned(std::initializer_list<uint32_t> values) {
  for (uint32_t v : values) {
    if (v % 8 != 0) return true;
  }
  return false;
}

std::map<uint32_t, uint32_t> ReferenceLevel(const std::map<uint32_t, uint32_t>& a, FakeDdr& ddr) {
  const uint32_t width = Arg(a, lregs::kWidth), height = Arg(a, lregs::kHeight);
  const uint32_t src_stride = Arg(a, lregs::kSrcStride), blur_stride = Arg(a, lregs::kBlurStride);
  const uint32_t next_width = Arg(a, lregs::kNextWidth), next_height = Arg(a, lregs::kNextHeight);
  const uint32_t edge = Arg(a, lregs::kEdge), threshold = Arg(a, lregs::kThreshold);
  std::map<uint32_t, uint32_t> out{{lregs::kCornerCount, 0}, {lregs::kStatus, 0}, {lregs::kCycles, 0}};
  if (width < lregs::kMinSize || height < lregs::kMinSize || width > lregs::kMaxWidthDefault ||
      height > lregs::kMaxHeightDefault || threshold > 255 || src_stride < width || blur_stride < width ||
      next_width > width || (next_width > 0 && (next_height > height || next_height == 0 ||
                                                Arg(a, lregs::kNextStride) < next_width))) {
    out[lregs::kStatus] = lregs::kStatusBadSize;
    return out;
  }
  if (Misaligned({Arg(a, lregs::kSrcAddr), src_stride, Arg(a, lregs::kCornerAddr), Arg(a, lregs::kBlurAddr),
                  blur_stride}) ||
      (next_width > 0 && Misaligned({Arg(a, lregs::kNextAddr), Arg(a, lregs::kNextStride), Arg(a, lregs::kCoefAddr)}))) {
    out[lregs::kStatus] = lregs::kStatusBadAlign;
    return out;
  }
  try {
    const cv::Mat level = ReadPlane(ddr, Arg(a, lregs::kSrcAddr), src_stride, width, height);
    std::vector<uint32_t> records;
    for (const FastCorner& c : DetectFast9(level, FastOptions{static_cast<int>(threshold)})) {
      if (c.x < static_cast<int>(edge) || c.y < static_cast<int>(edge) || c.x >= static_cast<int>(width) - static_cast<int>(edge) ||
          c.y >= static_cast<int>(height) - static_cast<int>(edge)) {
        continue;
      }
      records.push_back(drivers::PackOrbCorner(c.x, c.y, c.score));
    }
    const uint32_t capacity = Arg(a, lregs::kCornerCapacity);
    const size_t written = std::min<size_t>(records.size(), capacity);
    if (written > 0) std::memcpy(ddr.At(Arg(a, lregs::kCornerAddr), written * 4), records.data(), written * 4);
    out[lregs::kCornerCount] = static_cast<uint32_t>(records.size());
    if (records.size() > capacity) out[lregs::kStatus] |= lregs::kStatusOverflow;
    WritePlane(ddr, Arg(a, lregs::kBlurAddr), blur_stride, GaussianBlur7(level));
    if (next_width > 0) {
      std::vector<uint32_t> coefs(next_width + next_height);
      std::memcpy(coefs.data(), ddr.At(Arg(a, lregs::kCoefAddr), coefs.size() * 4), coefs.size() * 4);
      std::vector<OrbResizeTap> taps;
      for (uint32_t word : coefs) taps.push_back({drivers::OrbResizeCoefIndex0(word), drivers::OrbResizeCoefWeight1(word)});
      const cv::Size next(static_cast<int>(next_width), static_cast<int>(next_height));
      WritePlane(ddr, Arg(a, lregs::kNextAddr), Arg(a, lregs::kNextStride), ResizeWithOrbTaps(level, next, taps));
    }
    out[lregs::kCycles] = width * height;  // a model of one pixel per clock, not a measurement
  } catch (const DeviceError&) {
    out[lregs::kStatus] |= lregs::kStatusAxiError;
  } catch (const InputError&) {
    out[lregs::kStatus] |= lregs::kStatusBadSize;  // a coefficient word out of range
  }
  return out;
}

std::map<uint32_t, uint32_t> ReferencePatch(const std::map<uint32_t, uint32_t>& a, FakeDdr& ddr) {
  const uint32_t mode = Arg(a, pregs::kMode), width = Arg(a, pregs::kWidth), height = Arg(a, pregs::kHeight);
  const uint32_t count = Arg(a, pregs::kKpCount);
  std::map<uint32_t, uint32_t> out{{pregs::kStatus, 0}, {pregs::kCycles, 0}};
  if (mode > 1) {
    out[pregs::kStatus] = pregs::kStatusBadMode;
    return out;
  }
  if (count == 0) return out;
  if (width < 1 || height < 1 || width > pregs::kMaxSize || height > pregs::kMaxSize ||
      Arg(a, pregs::kLevelStride) < width || (mode == 1 && Arg(a, pregs::kBlurStride) < width)) {
    out[pregs::kStatus] = pregs::kStatusBadSize;
    return out;
  }
  if (Misaligned({Arg(a, pregs::kLevelAddr), Arg(a, pregs::kLevelStride), Arg(a, pregs::kKpAddr), Arg(a, pregs::kOutAddr)}) ||
      (mode == 1 && Misaligned({Arg(a, pregs::kBlurAddr), Arg(a, pregs::kBlurStride)}))) {
    out[pregs::kStatus] = pregs::kStatusBadAlign;
    return out;
  }
  try {
    const cv::Mat level = ReadPlane(ddr, Arg(a, pregs::kLevelAddr), Arg(a, pregs::kLevelStride), width, height);
    cv::Mat blur;
    if (mode == 1) blur = ReadPlane(ddr, Arg(a, pregs::kBlurAddr), Arg(a, pregs::kBlurStride), width, height);
    std::vector<uint32_t> list(count);
    std::memcpy(list.data(), ddr.At(Arg(a, pregs::kKpAddr), count * 4), count * 4);
    const size_t record_bytes = mode == 0 ? pregs::kHarrisRecordBytes : pregs::kDescribeRecordBytes;
    uint8_t* records = ddr.At(Arg(a, pregs::kOutAddr), count * record_bytes);
    const int radius = mode == 0 ? static_cast<int>(pregs::kHarrisRadius) : static_cast<int>(pregs::kBriefRadius);
    for (uint32_t i = 0; i < count; ++i) {
      const OrbCornerRecord c = drivers::UnpackOrbCorner(list[i]);
      uint8_t* record = records + i * record_bytes;
      if (c.x < radius || c.y < radius || c.x >= static_cast<int>(width) - radius || c.y >= static_cast<int>(height) - radius) {
        std::memset(record, 0, record_bytes);
        out[pregs::kStatus] |= pregs::kStatusBadKeypoint;
        continue;
      }
      if (mode == 0) {
        drivers::PackOrbHarrisRecord(HarrisScore(level, c.x, c.y), record);
      } else {
        drivers::OrbDescribeRecord r;
        const OrbMoments m = IntensityMoments(level, c.x, c.y);
        r.m10 = m.m10;
        r.m01 = m.m01;
        r.angle_bin = static_cast<uint8_t>(QuantizeOrbAngle(m.m10, m.m01));
        ComputeSteeredBrief(blur, c.x, c.y, r.angle_bin, r.descriptor);
        drivers::PackOrbDescribeRecord(r, record);
      }
    }
    out[pregs::kCycles] = count * (mode == 0 ? 20u : 400u);  // a model, not a measurement
  } catch (const DeviceError&) {
    out[pregs::kStatus] |= pregs::kStatusAxiError;
  }
  return out;
}

}  // namespace

FakeOrbKernels ReferenceOrbKernels() { return FakeOrbKernels{ReferenceLevel, ReferencePatch}; }

struct FakeOrbPlatform::State {
  struct Ip {
    DeviceInfo info;
    bool is_level = true;
    std::map<uint32_t, uint32_t> regs;  // argument and output registers
    bool busy = false, done = false;
    bool pending = false;  // started, its kernel not run yet: it runs while the driver waits
    // UIO's interrupt (uio_pdrv_genirq on a level line): an event is counted when the line is high and not
    // masked, and the line stays masked after it until EnableInterrupt; a wait takes a counted event.
    bool counted = false, masked = false;
    uint32_t gie = 0, ier = 0, isr = 0;
    FakeIpFaults faults;
    int runs = 0;
  };
  FakeDdr ddr;
  drivers::RegionAllocator allocator;
  FakeOrbKernels kernels;
  std::vector<Ip> ips;

  State(FakeOrbKernels k, size_t bytes)
      : allocator(0x1000'0000, bytes, "of the fake ORB platform's memory"), kernels(std::move(k)) {
    ddr.base = 0x1000'0000;
    ddr.bytes.assign(bytes, 0xA5);  // not zero: a driver must not rely on fresh memory being clear
  }
  Ip& Find(const std::string& name) {
    for (Ip& ip : ips) {
      if (ip.info.name == name) return ip;
    }
    throw std::logic_error("fake ORB platform has no " + name);
  }
};

namespace {

class FakeBuffer final : public drivers::DmaBuffer {
 public:
  FakeBuffer(std::shared_ptr<FakeOrbPlatform::State> state, uint64_t offset, size_t bytes)
      : state_(std::move(state)), offset_(offset), cpu_(bytes, 0x5A) {}
  ~FakeBuffer() override { state_->allocator.Free(offset_); }
  uint8_t* data() override { return cpu_.data(); }
  uint64_t bus_address() const override { return state_->allocator.base() + offset_; }
  size_t size() const override { return cpu_.size(); }
  void SyncForDevice() override { std::memcpy(state_->ddr.At(bus_address(), cpu_.size()), cpu_.data(), cpu_.size()); }
  void SyncForCpu() override { std::memcpy(cpu_.data(), state_->ddr.At(bus_address(), cpu_.size()), cpu_.size()); }

 private:
  std::shared_ptr<FakeOrbPlatform::State> state_;
  uint64_t offset_;
  std::vector<uint8_t> cpu_;
};

class FakeDevice final : public drivers::Device {
 public:
  FakeDevice(std::shared_ptr<FakeOrbPlatform::State> state, size_t index) : state_(std::move(state)), index_(index) {}
  const DeviceInfo& info() const override { return ip().info; }

  uint32_t Read32(uint32_t offset) override {
    auto& s = Check(offset);
    if (auto it = s.faults.read_override.find(offset); it != s.faults.read_override.end()) return it->second;
    const bool level = s.is_level;
    if (offset == 0x00) {
      const uint32_t v = (s.busy ? 0u : 0x4u) | (s.done ? 0x2u : 0u) | (s.busy ? 0x1u : 0u);
      s.done = false;  // clear on read
      return v;
    }
    if (offset == 0x04) return s.gie;
    if (offset == 0x08) return s.ier;
    if (offset == 0x0C) return s.isr;
    if (offset == (level ? lregs::kId : pregs::kId)) return level ? lregs::kIdValue : pregs::kIdValue;
    if (offset == (level ? lregs::kVersion : pregs::kVersion)) return level ? lregs::kVersionValue : pregs::kVersionValue;
    if (level && offset == lregs::kMaxWidth) return lregs::kMaxWidthDefault;
    if (level && offset == lregs::kMaxHeight) return lregs::kMaxHeightDefault;
    auto it = s.regs.find(offset);
    return it == s.regs.end() ? 0 : it->second;
  }

  void Write32(uint32_t offset, uint32_t value) override {
    auto& s = Check(offset);
    if (offset == 0x00) {
      if ((value & 1u) && !s.busy) Run(s);
      return;
    }
    if (offset == 0x04) s.gie = value & 1u;
    else if (offset == 0x08) s.ier = value & 3u;
    else if (offset == 0x0C) s.isr ^= value & 3u;
    else s.regs[offset] = value;
    Sense(s);
  }

  void EnableInterrupt() override {
    ip().masked = false;
    Sense(ip());
  }
  void DiscardInterrupts() override { ip().counted = false; }

  bool WaitInterrupt(std::chrono::microseconds) override {
    auto& s = ip();
    if (!s.counted && s.pending && !s.faults.hang) Complete(s);
    if (!s.counted) return false;  // the fake's time does not pass
    s.counted = false;
    return true;
  }

 private:
  FakeOrbPlatform::State::Ip& ip() const { return state_->ips[index_]; }

  FakeOrbPlatform::State::Ip& Check(uint32_t offset) {
    auto& s = ip();
    const uint32_t span = s.is_level ? lregs::kAddressSpan : pregs::kAddressSpan;
    if (offset % 4 != 0 || offset >= span) {
      throw InputError("register offset " + std::to_string(offset) + " of " + s.info.name + " is outside its map");
    }
    if (s.faults.slverr_address != 0 && s.faults.slverr_address == s.info.base_address + offset) {
      throw DeviceError("fake: AXI SLVERR at " + std::to_string(s.info.base_address + offset) + " (" + s.info.name + ")");
    }
    return s;
  }

  static void Sense(FakeOrbPlatform::State::Ip& s) {
    if (s.gie && (s.isr & s.ier) != 0 && !s.masked) s.counted = s.masked = true;
  }

  void Run(FakeOrbPlatform::State::Ip& s) {
    ++s.runs;
    s.busy = true;
    s.pending = true;
  }

  void Complete(FakeOrbPlatform::State::Ip& s) {
    s.pending = false;
    const auto outputs = (s.is_level ? state_->kernels.level : state_->kernels.patch)(s.regs, state_->ddr);
    for (const auto& [offset, value] : outputs) s.regs[offset] = value;
    s.regs[s.is_level ? lregs::kStatus : pregs::kStatus] |= s.faults.status_or;
    s.busy = false;
    s.done = true;
    s.isr |= s.ier & 1u;
    Sense(s);
  }

  std::shared_ptr<FakeOrbPlatform::State> state_;
  size_t index_;
};

}  // namespace

FakeOrbPlatform::FakeOrbPlatform(FakeOrbKernels kernels, size_t ddr_bytes, bool with_patch)
    : state_(std::make_shared<State>(std::move(kernels), ddr_bytes)) {
  State::Ip level;
  level.info = DeviceInfo{"orb_level_accel", 0x4000'0000, 0x1'0000, "fake slot 0"};
  level.info.compatible = {drivers::OrbLevelAccelCompatible(), "generic-uio"};
  level.is_level = true;
  state_->ips.push_back(level);
  if (with_patch) {
    State::Ip patch;
    patch.info = DeviceInfo{"orb_patch_accel", 0x4001'0000, 0x1'0000, "fake slot 1"};
    patch.info.compatible = {drivers::OrbPatchAccelCompatible(), "generic-uio"};
    patch.is_level = false;
    state_->ips.push_back(patch);
  }
}

FakeOrbPlatform::~FakeOrbPlatform() = default;

std::vector<DeviceInfo> FakeOrbPlatform::List() const {
  std::vector<DeviceInfo> list;
  for (const auto& ip : state_->ips) list.push_back(ip.info);
  return list;
}

std::unique_ptr<drivers::Device> FakeOrbPlatform::Open(const std::string& device_name) {
  for (size_t i = 0; i < state_->ips.size(); ++i) {
    if (state_->ips[i].info.name == device_name) return std::make_unique<FakeDevice>(state_, i);
  }
  throw DeviceError("fake ORB platform has no device '" + device_name + "'");
}

std::unique_ptr<drivers::DmaBuffer> FakeOrbPlatform::Allocate(size_t bytes, size_t alignment) {
  const uint64_t offset = state_->allocator.Allocate(bytes, alignment);
  return std::make_unique<FakeBuffer>(state_, offset, bytes);
}

drivers::DmaRegion FakeOrbPlatform::dma_region() const {
  return drivers::DmaRegion{state_->ddr.base, state_->ddr.bytes.size()};
}

bool FakeOrbPlatform::ResetFabric() {
  for (auto& ip : state_->ips) {
    // The IPs' registers reset; the events UIO counted before stay counted (the driver drops them).
    ip.busy = ip.done = ip.pending = false;
    ip.isr = ip.gie = ip.ier = 0;
  }
  return true;
}

FakeIpFaults& FakeOrbPlatform::faults(const std::string& device_name) { return state_->Find(device_name).faults; }
drivers::DeviceInfo& FakeOrbPlatform::node(const std::string& device_name) { return state_->Find(device_name).info; }
void FakeOrbPlatform::LeaveInterruptPending(const std::string& device_name) {
  auto& ip = state_->Find(device_name);
  ip.counted = ip.masked = true;
}
int FakeOrbPlatform::runs(const std::string& device_name) const { return state_->Find(device_name).runs; }
size_t FakeOrbPlatform::buffers_in_use() const { return state_->allocator.blocks_in_use(); }

}  // namespace covis::test
