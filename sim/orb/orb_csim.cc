#include "sim/orb/orb_csim.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include <opencv2/core.hpp>

#include "drivers/device/errors.h"
#include "hls/orb/orb_level_accel.h"
#include "hls/orb/orb_patch_accel.h"

namespace covis::sim {
namespace {

using Words = std::vector<ap_uint<64>>;

size_t RoundUp8(size_t n) { return (n + 7) / 8 * 8; }

// Bytes a run touches of a row buffer.
size_t RowBytes(uint32_t stride, uint32_t width, uint32_t height) {
  if (height == 0 || width == 0) return 0;
  return static_cast<size_t>(height - 1) * stride + RoundUp8(width);
}

struct Region {
  uint64_t addr = 0;
  size_t bytes = 0;
};

bool Inside(const OrbBusMemory& m, const Region& r) {
  if (r.bytes == 0) return true;
  return r.addr >= m.base && r.addr - m.base <= m.size && r.bytes <= m.size - (r.addr - m.base);
}

Words Load(const OrbBusMemory& m, const Region& r) {
  Words words(std::max<size_t>(r.bytes / 8, 1));
  for (size_t i = 0; i < r.bytes / 8; ++i) {
    uint64_t v;
    std::memcpy(&v, m.data + (r.addr - m.base) + 8 * i, 8);
    words[i] = v;
  }
  return words;
}

void Store(const OrbBusMemory& m, const Region& r, const Words& words, size_t bytes) {
  for (size_t i = 0; i < bytes / 8; ++i) {
    const uint64_t v = words[i].to_uint64();
    std::memcpy(m.data + (r.addr - m.base) + 8 * i, &v, 8);
  }
}

std::string StatusText(uint32_t v) {
  char text[16];
  std::snprintf(text, sizeof(text), "0x%X", v);
  return text;
}

}  // namespace

OrbLevelOutRegs RunOrbLevelCsim(const OrbBusMemory& memory, const OrbLevelRegs& r) {
  OrbLevelOutRegs out;
  const bool resize = r.next_width != 0;
  unsigned status = OrbLevelParamStatus(r.src_stride, r.width, r.height, r.threshold, r.edge, r.blur_stride,
                                        r.next_stride, r.next_width, resize ? r.next_height : 0);
  // The kernel's pointers are word pointers: a misaligned address cannot reach it, so the wrapper answers it.
  if ((r.src_addr | r.corner_addr | r.blur_addr | (resize ? (r.next_addr | r.coef_addr) : 0u)) & 7u) {
    status |= kOrbLevelStatusBadAlign;
  }
  if (status != 0) {
    out.status = status;
    return out;
  }
  const Region src{r.src_addr, RowBytes(r.src_stride, r.width, r.height)};
  const Region blur{r.blur_addr, RowBytes(r.blur_stride, r.width, r.height)};
  const Region next{r.next_addr, resize ? RowBytes(r.next_stride, r.next_width, r.next_height) : 0};
  const Region coef{r.coef_addr, resize ? 8 * ((static_cast<size_t>(r.next_width) + r.next_height + 1) / 2) : 0};
  const Region corners{r.corner_addr, 8 * ((static_cast<size_t>(r.corner_capacity) + 1) / 2)};
  for (const Region& region : {src, blur, next, coef, corners}) {
    if (!Inside(memory, region)) {
      out.status = kOrbLevelStatusAxiError;
      return out;
    }
  }
  const Words src_words = Load(memory, src);
  const Words coef_words = Load(memory, coef);
  Words blur_words = Load(memory, blur);
  Words next_words = Load(memory, next);
  Words corner_words = Load(memory, corners);
  ap_uint<32> count = 0, kernel_status = 0, cycles = 0;
  orb_level_accel(src_words.data(), r.src_stride, r.width, r.height, r.threshold, r.edge, corner_words.data(),
                  r.corner_capacity, blur_words.data(), r.blur_stride, next_words.data(), r.next_stride, r.next_width,
                  r.next_height, coef_words.data(), count, kernel_status, cycles);
  Store(memory, blur, blur_words, blur.bytes);
  Store(memory, next, next_words, next.bytes);
  const size_t written = std::min<size_t>(count.to_uint(), r.corner_capacity);
  Store(memory, corners, corner_words, 8 * ((written + 1) / 2));
  out.corner_count = count.to_uint();
  out.status = kernel_status.to_uint();
  out.cycles = cycles.to_uint();
  return out;
}

OrbPatchOutRegs RunOrbPatchCsim(const OrbBusMemory& memory, const OrbPatchRegs& r) {
  OrbPatchOutRegs out;
  unsigned status = OrbPatchParamStatus(r.mode, r.level_stride, r.blur_stride, r.width, r.height);
  const bool describe = r.mode == kOrbPatchModeDescribe;
  if (status == 0 && ((r.level_addr | r.kp_addr | r.out_addr | (describe ? r.blur_addr : 0u)) & 7u)) {
    status |= kOrbPatchStatusBadAlign;
  }
  if (status != 0 || r.kp_count == 0) {
    out.status = status;
    return out;
  }
  const Region level{r.level_addr, RowBytes(r.level_stride, r.width, r.height)};
  const Region blur{r.blur_addr, describe ? RowBytes(r.blur_stride, r.width, r.height) : 0};
  const Region kp{r.kp_addr, 8 * ((static_cast<size_t>(r.kp_count) + 1) / 2)};
  const Region records{r.out_addr, static_cast<size_t>(r.kp_count) * 8 * (describe ? kOrbDescribeRecordWords : 1)};
  for (const Region& region : {level, blur, kp, records}) {
    if (!Inside(memory, region)) {
      out.status = kOrbPatchStatusAxiError;
      return out;
    }
  }
  const Words level_words = Load(memory, level);
  const Words blur_words = Load(memory, blur);
  const Words kp_words = Load(memory, kp);
  Words out_words = Load(memory, records);
  ap_uint<32> kernel_status = 0, cycles = 0;
  orb_patch_accel(r.mode, level_words.data(), r.level_stride, blur_words.data(), r.blur_stride, r.width, r.height,
                  kp_words.data(), r.kp_count, out_words.data(), kernel_status, cycles);
  Store(memory, records, out_words, records.bytes);
  out.status = kernel_status.to_uint();
  out.cycles = cycles.to_uint();
  return out;
}

namespace {

// A private bus memory for the per-image conveniences: buffers placed one after another, 8-byte aligned, from a
// non-zero base so that address arithmetic is exercised.
class ScratchMemory {
 public:
  uint32_t Allocate(size_t bytes) {
    const uint32_t addr = static_cast<uint32_t>(kBase + bytes_.size());
    bytes_.resize(bytes_.size() + RoundUp8(std::max<size_t>(bytes, 8)), 0);
    return addr;
  }
  uint32_t PutImage(const cv::Mat& image, uint32_t* stride) {
    *stride = static_cast<uint32_t>(RoundUp8(image.cols));
    const uint32_t addr = Allocate(static_cast<size_t>(*stride) * image.rows);
    for (int y = 0; y < image.rows; ++y) std::memcpy(At(addr) + static_cast<size_t>(y) * *stride, image.ptr(y), image.cols);
    return addr;
  }
  cv::Mat GetImage(uint32_t addr, uint32_t stride, int width, int height) {
    cv::Mat image(height, width, CV_8UC1);
    for (int y = 0; y < height; ++y) std::memcpy(image.ptr(y), At(addr) + static_cast<size_t>(y) * stride, width);
    return image;
  }
  uint8_t* At(uint32_t addr) { return bytes_.data() + (addr - kBase); }
  OrbBusMemory Bus() { return OrbBusMemory{bytes_.data(), bytes_.size(), kBase}; }

 private:
  static constexpr uint32_t kBase = 0x10000000u;
  std::vector<uint8_t> bytes_;
};

void CheckLevelImage(const cv::Mat& image, const char* what) {
  if (image.empty() || image.type() != CV_8UC1) throw InputError(std::string(what) + ": expected a CV_8UC1 image");
}

uint32_t KeypointRecords(ScratchMemory* memory, const std::vector<drivers::OrbCornerRecord>& keypoints) {
  const uint32_t addr = memory->Allocate(drivers::kOrbCornerRecordBytes * keypoints.size());
  for (size_t i = 0; i < keypoints.size(); ++i) {
    const uint32_t word = drivers::PackOrbCorner(static_cast<uint32_t>(keypoints[i].x),
                                                 static_cast<uint32_t>(keypoints[i].y), 0);
    std::memcpy(memory->At(addr) + drivers::kOrbCornerRecordBytes * i, &word, drivers::kOrbCornerRecordBytes);
  }
  return addr;
}

}  // namespace

OrbLevelCsimOutput RunOrbLevelOnImage(const cv::Mat& level, int threshold, int edge, cv::Size next_size,
                                      const std::vector<uint32_t>& coef_words) {
  CheckLevelImage(level, "orb_level C-sim");
  ScratchMemory memory;
  OrbLevelRegs regs;
  regs.src_addr = memory.PutImage(level, &regs.src_stride);
  regs.width = static_cast<uint32_t>(level.cols);
  regs.height = static_cast<uint32_t>(level.rows);
  regs.threshold = static_cast<uint32_t>(threshold);
  regs.edge = static_cast<uint32_t>(edge);
  // Strict 3x3 maxima are never adjacent: at most ceil(w/2) * ceil(h/2) corners, so the list cannot overflow.
  regs.corner_capacity = static_cast<uint32_t>(((level.cols + 1) / 2) * ((level.rows + 1) / 2));
  regs.corner_addr = memory.Allocate(4 * static_cast<size_t>(regs.corner_capacity));
  regs.blur_stride = regs.src_stride;
  regs.blur_addr = memory.Allocate(static_cast<size_t>(regs.blur_stride) * level.rows);
  if (next_size.width > 0) {
    regs.next_width = static_cast<uint32_t>(next_size.width);
    regs.next_height = static_cast<uint32_t>(next_size.height);
    regs.next_stride = static_cast<uint32_t>(RoundUp8(next_size.width));
    regs.next_addr = memory.Allocate(static_cast<size_t>(regs.next_stride) * next_size.height);
    regs.coef_addr = memory.Allocate(drivers::kOrbCoefWordBytes * coef_words.size());
    std::memcpy(memory.At(regs.coef_addr), coef_words.data(), drivers::kOrbCoefWordBytes * coef_words.size());
  }
  const OrbLevelOutRegs result = RunOrbLevelCsim(memory.Bus(), regs);
  if (result.status != 0) {
    throw DeviceError("orb_level C-sim: status " + StatusText(result.status) + " on a " + std::to_string(level.cols) + "x" +
                      std::to_string(level.rows) + " level");
  }
  OrbLevelCsimOutput out;
  out.corner_count = result.corner_count;
  out.cycles = result.cycles;
  std::vector<uint32_t> records(result.corner_count);
  if (!records.empty()) std::memcpy(records.data(), memory.At(regs.corner_addr), 4 * records.size());
  out.corners = drivers::UnpackOrbCorners(records.data(), records.size());
  out.blurred = memory.GetImage(regs.blur_addr, regs.blur_stride, level.cols, level.rows);
  if (next_size.width > 0) out.next = memory.GetImage(regs.next_addr, regs.next_stride, next_size.width, next_size.height);
  return out;
}

namespace {

// One orb_patch run on `level` (and `blurred`, for describe) for `corners`: the records it wrote, `record_bytes`
// each, in keypoint order.
std::vector<uint8_t> RunOrbPatchOnImage(const cv::Mat& level, const cv::Mat* blurred,
                                        const std::vector<drivers::OrbCornerRecord>& corners, uint32_t mode,
                                        size_t record_bytes, const char* what, uint32_t* cycles) {
  ScratchMemory memory;
  OrbPatchRegs regs;
  regs.mode = mode;
  regs.level_addr = memory.PutImage(level, &regs.level_stride);
  if (blurred != nullptr) regs.blur_addr = memory.PutImage(*blurred, &regs.blur_stride);
  regs.width = static_cast<uint32_t>(level.cols);
  regs.height = static_cast<uint32_t>(level.rows);
  regs.kp_addr = KeypointRecords(&memory, corners);
  regs.kp_count = static_cast<uint32_t>(corners.size());
  regs.out_addr = memory.Allocate(record_bytes * corners.size());
  const OrbPatchOutRegs result = RunOrbPatchCsim(memory.Bus(), regs);
  if (result.status != 0) throw DeviceError(std::string("orb_patch C-sim (") + what + "): status " + StatusText(result.status));
  if (cycles != nullptr) *cycles = result.cycles;
  const uint8_t* out = memory.At(regs.out_addr);
  return std::vector<uint8_t>(out, out + record_bytes * corners.size());
}

}  // namespace

std::vector<int64_t> RunOrbHarrisOnImage(const cv::Mat& level, const std::vector<drivers::OrbCornerRecord>& corners,
                                         uint32_t* cycles) {
  CheckLevelImage(level, "orb_patch C-sim");
  std::vector<int64_t> harris;
  if (cycles != nullptr) *cycles = 0;
  if (corners.empty()) return harris;
  const std::vector<uint8_t> out = RunOrbPatchOnImage(level, nullptr, corners, kOrbPatchModeHarris,
                                                      drivers::kOrbHarrisRecordBytes, "Harris", cycles);
  for (size_t i = 0; i < corners.size(); ++i) {
    harris.push_back(drivers::UnpackOrbHarrisRecord(out.data() + drivers::kOrbHarrisRecordBytes * i));
  }
  return harris;
}

std::vector<drivers::OrbDescribeRecord> RunOrbDescribeOnImage(const cv::Mat& level, const cv::Mat& blurred,
                                                              const std::vector<drivers::OrbCornerRecord>& keypoints,
                                                              uint32_t* cycles) {
  CheckLevelImage(level, "orb_patch C-sim");
  CheckLevelImage(blurred, "orb_patch C-sim blurred level");
  if (blurred.size() != level.size()) throw InputError("orb_patch C-sim: blurred level size differs from the level");
  std::vector<drivers::OrbDescribeRecord> records;
  if (cycles != nullptr) *cycles = 0;
  if (keypoints.empty()) return records;
  const std::vector<uint8_t> out = RunOrbPatchOnImage(level, &blurred, keypoints, kOrbPatchModeDescribe,
                                                      drivers::kOrbDescribeRecordBytes, "describe", cycles);
  for (size_t i = 0; i < keypoints.size(); ++i) {
    records.push_back(drivers::UnpackOrbDescribeRecord(out.data() + drivers::kOrbDescribeRecordBytes * i));
  }
  return records;
}

namespace {

constexpr uint32_t kBase = 0x10000000u;  // non-zero, so that address arithmetic is exercised

std::string SizeText(uint32_t width, uint32_t height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace

void OrbCsimIps::CheckImageSize(uint32_t width, uint32_t height) const {
  if (width > drivers::kOrbMaxLevelSide || height > drivers::kOrbMaxLevelSide || width > kOrbLevelMaxWidth ||
      height > kOrbLevelMaxHeight) {
    throw DeviceError("orb_level C-sim: image " + SizeText(width, height) + " exceeds the kernel's line buffers (" +
                      "COVIS_ORB_MAX_WIDTH " + std::to_string(kOrbLevelMaxWidth) + ", COVIS_ORB_MAX_HEIGHT " +
                      std::to_string(kOrbLevelMaxHeight) + ")");
  }
}

uint32_t OrbCsimIps::Allocate(size_t bytes) {
  const uint32_t address = static_cast<uint32_t>(kBase + memory_.size());
  memory_.resize(memory_.size() + RoundUp8(std::max<size_t>(bytes, 8)), 0);
  return address;
}

uint8_t* OrbCsimIps::At(uint32_t address) { return memory_.data() + (address - kBase); }

OrbBusMemory OrbCsimIps::Bus() { return OrbBusMemory{memory_.data(), memory_.size(), kBase}; }

void OrbCsimIps::Prepare(const drivers::OrbFrameShape& shape) {
  if (!levels_.empty() && shape_ == shape) return;
  shape_ = shape;
  levels_.assign(shape.levels.size(), Level{});
  memory_.clear();
  uint32_t next_image = 0;
  for (size_t k = 0; k < shape.levels.size(); ++k) {
    const drivers::OrbLevelShape& ls = shape.levels[k];
    Level& level = levels_[k];
    level.stride = static_cast<uint32_t>(RoundUp8(ls.width));
    level.image = k == 0 ? Allocate(static_cast<size_t>(level.stride) * ls.height) : next_image;
    level.blur = Allocate(static_cast<size_t>(level.stride) * ls.height);
    const uint32_t inner_w = ls.width > 2 * shape.edge ? ls.width - 2 * shape.edge : 0;
    const uint32_t inner_h = ls.height > 2 * shape.edge ? ls.height - 2 * shape.edge : 0;
    level.corner_capacity = (inner_w + 1) / 2 * ((inner_h + 1) / 2);
    level.corners = Allocate(drivers::kOrbCornerRecordBytes * level.corner_capacity);
    if (ls.next_width != 0) {
      next_image = Allocate(static_cast<size_t>(RoundUp8(ls.next_width)) * ls.next_height);
      level.coefs = Allocate(drivers::kOrbCoefWordBytes * ls.coef_words.size());
      std::memcpy(At(level.coefs), ls.coef_words.data(), drivers::kOrbCoefWordBytes * ls.coef_words.size());
    }
  }
  frame_bytes_ = memory_.size();
}

void OrbCsimIps::LoadImage(const uint8_t* pixels, size_t step) {
  const drivers::OrbLevelShape& ls = shape_.levels.at(0);
  for (uint32_t y = 0; y < ls.height; ++y) {
    uint8_t* row = At(levels_[0].image) + static_cast<size_t>(y) * levels_[0].stride;
    std::memcpy(row, pixels + y * step, ls.width);
    std::memset(row + ls.width, 0, levels_[0].stride - ls.width);
  }
}

void OrbCsimIps::StartLevel(int k, uint32_t threshold) {
  const drivers::OrbLevelShape& ls = shape_.levels.at(k);
  Level& level = levels_[k];
  OrbLevelRegs regs;
  regs.src_addr = level.image;
  regs.src_stride = level.stride;
  regs.width = ls.width;
  regs.height = ls.height;
  regs.threshold = threshold;
  regs.edge = shape_.edge;
  regs.corner_addr = level.corners;
  regs.corner_capacity = level.corner_capacity;
  regs.blur_addr = level.blur;
  regs.blur_stride = level.stride;
  if (ls.next_width != 0) {
    regs.next_addr = levels_[k + 1].image;
    regs.next_stride = levels_[k + 1].stride;
    regs.next_width = ls.next_width;
    regs.next_height = ls.next_height;
    regs.coef_addr = level.coefs;
  }
  level.result = RunOrbLevelCsim(Bus(), regs);
}

drivers::OrbLevelPass OrbCsimIps::WaitLevel(int k) {
  const drivers::OrbLevelShape& ls = shape_.levels.at(k);
  const Level& level = levels_[k];
  if (level.result.status != 0) {
    throw DeviceError("orb_level C-sim: status " + StatusText(level.result.status) + " on a " +
                      SizeText(ls.width, ls.height) + " level");
  }
  std::vector<uint32_t> words(level.result.corner_count);
  if (!words.empty()) std::memcpy(words.data(), At(level.corners), drivers::kOrbCornerRecordBytes * words.size());
  drivers::OrbLevelPass pass;
  pass.corners = drivers::UnpackOrbCorners(words.data(), words.size());
  pass.cycles = level.result.cycles;
  const size_t bad = drivers::FirstMisplacedOrbCorner(pass.corners, ls.width, ls.height, shape_.edge);
  if (bad < pass.corners.size()) {
    throw DeviceError("orb_level C-sim: corner record " + std::to_string(bad) + " of a " +
                      SizeText(ls.width, ls.height) + " level is not inside the edge in raster order");
  }
  return pass;
}

OrbPatchOutRegs OrbCsimIps::RunPatch(int k, uint32_t mode, const std::vector<drivers::OrbCornerRecord>& keypoints,
                                     size_t record_bytes, const char* what) {
  const drivers::OrbLevelShape& ls = shape_.levels.at(k);
  const Level& level = levels_[k];
  memory_.resize(frame_bytes_);
  const std::vector<uint32_t> list = drivers::PackOrbCorners(keypoints);
  const uint32_t list_address = Allocate(drivers::kOrbCornerRecordBytes * list.size());
  std::memcpy(At(list_address), list.data(), drivers::kOrbCornerRecordBytes * list.size());
  records_ = Allocate(record_bytes * keypoints.size());
  OrbPatchRegs regs;
  regs.mode = mode;
  regs.level_addr = level.image;
  regs.level_stride = level.stride;
  regs.blur_addr = level.blur;
  regs.blur_stride = level.stride;
  regs.width = ls.width;
  regs.height = ls.height;
  regs.kp_addr = list_address;
  regs.kp_count = static_cast<uint32_t>(keypoints.size());
  regs.out_addr = records_;
  const OrbPatchOutRegs result = RunOrbPatchCsim(Bus(), regs);
  if (result.status != 0) {
    throw DeviceError(std::string("orb_patch C-sim (") + what + "): status " + StatusText(result.status));
  }
  return result;
}

drivers::OrbHarrisPass OrbCsimIps::RunHarris(int k, const std::vector<drivers::OrbCornerRecord>& keypoints) {
  drivers::OrbHarrisPass pass;
  if (keypoints.empty()) return pass;
  pass.cycles = RunPatch(k, kOrbPatchModeHarris, keypoints, drivers::kOrbHarrisRecordBytes, "Harris").cycles;
  for (size_t i = 0; i < keypoints.size(); ++i) {
    pass.scores.push_back(drivers::UnpackOrbHarrisRecord(At(records_) + drivers::kOrbHarrisRecordBytes * i));
  }
  return pass;
}

drivers::OrbDescribePass OrbCsimIps::RunDescribe(int k, const std::vector<drivers::OrbCornerRecord>& keypoints) {
  drivers::OrbDescribePass pass;
  if (keypoints.empty()) return pass;
  pass.cycles = RunPatch(k, kOrbPatchModeDescribe, keypoints, drivers::kOrbDescribeRecordBytes, "describe").cycles;
  for (size_t i = 0; i < keypoints.size(); ++i) {
    try {
      pass.records.push_back(drivers::UnpackOrbDescribeRecord(At(records_) + drivers::kOrbDescribeRecordBytes * i));
    } catch (const DeviceError& e) {
      throw DeviceError(DescribeRecordPlace(k, i) + ": " + e.what());
    }
  }
  return pass;
}

std::string OrbCsimIps::DescribeRecordPlace(int k, size_t i) const {
  return "orb_patch C-sim: describe record " + std::to_string(i) + " of level " + std::to_string(k);
}

}  // namespace covis::sim
