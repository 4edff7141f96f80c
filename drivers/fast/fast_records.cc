#include "drivers/fast/fast_records.h"

#include "drivers/device/hex.h"

namespace covis::drivers {

uint32_t PackFastRecord(uint32_t x, uint32_t y, uint32_t score) {
  return ((score & 0xFFu) << 24) | ((y & 0xFFFu) << 12) | (x & 0xFFFu);
}

FastRecord UnpackFastRecord(uint32_t record) {
  return FastRecord{record & 0xFFFu, (record >> 12) & 0xFFFu, (record >> 24) & 0xFFu};
}

bool IsValidFastCorner(const FastRecord& record, const FastRecord* previous, uint32_t width, uint32_t height) {
  const bool inside = record.x >= 3 && record.y >= 3 && record.x + 3 < width && record.y + 3 < height;
  const bool raster = !previous || record.y > previous->y || (record.y == previous->y && record.x > previous->x);
  return inside && record.score != 0 && raster;
}

size_t FastMaxRecords(uint32_t width, uint32_t height) {
  return (static_cast<size_t>(width) + 1) / 2 * ((static_cast<size_t>(height) + 1) / 2) + 1;
}

std::vector<FastPixel> PackFastFrame(const uint8_t* pixels, size_t stride, uint32_t width, uint32_t height) {
  std::vector<FastPixel> beats;
  beats.reserve(static_cast<size_t>(width) * height);
  for (uint32_t y = 0; y < height; ++y) {
    const uint8_t* row = pixels + y * stride;
    for (uint32_t x = 0; x < width; ++x) beats.push_back(FastPixel{row[x], x == 0 && y == 0, x == width - 1});
  }
  return beats;
}

void FastCornerDecoder::Push(uint32_t data, bool last) {
  if (!error_.empty()) return;
  if (terminated_) {
    error_ = "beat after the terminator (data " + Hex(data) + ")";
    return;
  }
  if (IsFastTerminator(data)) {
    if (!last) {
      error_ = "terminator record without TLAST after " + std::to_string(corners_.size()) + " corners";
      return;
    }
    terminated_ = true;
    return;
  }
  if (last) {
    error_ = "TLAST on a corner record (index " + std::to_string(corners_.size()) + ") instead of the terminator";
    return;
  }
  corners_.push_back(UnpackFastRecord(data));
}

std::string FastCornerDecoder::StreamError() const {
  if (terminated()) return "";
  return error_.empty() ? "no terminator" : error_;
}

}  // namespace covis::drivers
