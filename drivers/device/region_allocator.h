#pragma once
// First-fit allocator over one contiguous DMA region (a u-dma-buf on the board, the DDR model in the twin).
// Both backends hand out buffers as slices of a single physically contiguous region, so a driver never needs
// scatter-gather.

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace covis::drivers {

class RegionAllocator {
 public:
  RegionAllocator(uint64_t base, uint64_t size, std::string what);

  // Offset of a free block of `bytes` (rounded up to `alignment`, a power of two) inside the region; DeviceError
  // when it does not fit (message names the region and the sizes).
  uint64_t Allocate(uint64_t bytes, uint64_t alignment);
  // Returns a block given out by Allocate(); anything else is a programming error (std::logic_error).
  void Free(uint64_t offset);

  uint64_t base() const { return base_; }
  uint64_t size() const { return size_; }
  uint64_t bytes_in_use() const;
  size_t blocks_in_use() const;

 private:
  uint64_t base_;
  uint64_t size_;
  std::string what_;
  mutable std::mutex mutex_;
  std::map<uint64_t, uint64_t> used_;  // offset -> size
};

}  // namespace covis::drivers
