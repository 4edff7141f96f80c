#include "drivers/device/region_allocator.h"

#include <algorithm>
#include <stdexcept>

#include "drivers/device/errors.h"

namespace covis::drivers {

RegionAllocator::RegionAllocator(uint64_t base, uint64_t size, std::string what)
    : base_(base), size_(size), what_(std::move(what)) {}

uint64_t RegionAllocator::Allocate(uint64_t bytes, uint64_t alignment) {
  if (alignment == 0 || (alignment & (alignment - 1)) != 0) {
    throw std::invalid_argument("RegionAllocator: alignment " + std::to_string(alignment) + " is not a power of two");
  }
  if (bytes == 0) bytes = 1;
  std::lock_guard<std::mutex> lock(mutex_);
  // Alignment is of the bus address, not of the offset.
  auto align = [&](uint64_t offset) { return ((base_ + offset + alignment - 1) & ~(alignment - 1)) - base_; };
  uint64_t candidate = align(0);
  for (const auto& [offset, length] : used_) {
    if (candidate + bytes <= offset) break;
    candidate = align(std::max(candidate, offset + length));
  }
  if (candidate > size_ || bytes > size_ - candidate) {
    uint64_t in_use = 0;
    for (const auto& [offset, length] : used_) in_use += length;
    throw DeviceError("DMA region " + what_ + " (" + std::to_string(size_) + " bytes, " +
                      std::to_string(in_use) + " in use) has no room for a buffer of " + std::to_string(bytes) +
                      " bytes aligned to " + std::to_string(alignment));
  }
  used_[candidate] = bytes;
  return candidate;
}

void RegionAllocator::Free(uint64_t offset) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (used_.erase(offset) == 0) throw std::logic_error("RegionAllocator::Free of an offset never allocated");
}

uint64_t RegionAllocator::bytes_in_use() const {
  std::lock_guard<std::mutex> lock(mutex_);
  uint64_t total = 0;
  for (const auto& [offset, length] : used_) total += length;
  return total;
}

size_t RegionAllocator::blocks_in_use() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return used_.size();
}

}  // namespace covis::drivers
