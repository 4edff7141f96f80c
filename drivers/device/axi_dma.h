#pragma once
// Driver of a simple-mode AXI DMA (Xilinx PG021 register map; the twin's hw/top/rtl/axis_dma.sv has the same
// map), written only against the device interface. One MM2S channel feeds an accelerator's input stream, one
// S2MM channel writes its output stream; the device's interrupt line is the S2MM interrupt.

#include <chrono>
#include <cstdint>
#include <string>

#include "drivers/device/device.h"

namespace covis::drivers {

namespace dma {
inline constexpr uint32_t kMm2sCr = 0x00, kMm2sSr = 0x04, kMm2sSa = 0x18, kMm2sSaMsb = 0x1C, kMm2sLength = 0x28;
inline constexpr uint32_t kS2mmCr = 0x30, kS2mmSr = 0x34, kS2mmDa = 0x48, kS2mmDaMsb = 0x4C, kS2mmLength = 0x58;
inline constexpr uint32_t kCrRunStop = 1u << 0, kCrReset = 1u << 2, kCrIocIrqEn = 1u << 12, kCrErrIrqEn = 1u << 14;
inline constexpr uint32_t kSrHalted = 1u << 0, kSrIdle = 1u << 1, kSrIntErr = 1u << 4, kSrSlvErr = 1u << 5,
                          kSrDecErr = 1u << 6, kSrIocIrq = 1u << 12, kSrErrIrq = 1u << 14;
inline constexpr uint32_t kSrErrors = kSrIntErr | kSrSlvErr | kSrDecErr;
// Without the data realignment engine both addresses must be aligned to the memory word (64 bits on HP).
inline constexpr uint64_t kAddressAlignment = 8;
}  // namespace dma

// How the device tree names a DMA engine used this way (PG021 has no ID register to tell). Not Xilinx's
// "xlnx,axi-dma-1.00.a", which would bind the kernel's own DMA driver instead of generic-uio.
inline constexpr char kAxiDmaCompatible[] = "covis,axi-dma-simple";

struct AxiDmaOptions {
  int length_bits = 23;  // the IP's c_sg_length_width (8..26): the largest transfer is 2^bits - 1 bytes
  std::chrono::microseconds reset_timeout{1000};

  void Check() const;  // InputError naming the field
};

class AxiDma {
 public:
  AxiDma(Device& device, const AxiDmaOptions& options, const DmaRegion& region);

  // Soft reset of both channels, then both set running with S2MM interrupts (completion, error) enabled, the
  // status acknowledged and interrupt events from before the reset dropped. DeviceError when the reset bit does
  // not clear in time.
  void Reset();

  // Whether `bytes` of `buffer` can be one transfer: inside the buffer, within the length register, aligned, inside
  // the DMA region. DeviceError with the reason, before any register is touched.
  void CheckTransfer(const DmaBuffer& buffer, size_t bytes, const char* what) const;

  void StartS2mm(const DmaBuffer& buffer, size_t capacity);  // arm the receive side first
  // Writing LENGTH starts a transfer, so while the previous one is not known to have completed (CheckMm2sDone saw
  // it Idle), MM2S must report Idle first (PG021 MM2S_DMASR bit 1; in direct register mode it reads 0 before the
  // first transfer after a reset, so that one is not checked). DeviceError naming both transfers otherwise.
  void StartMm2s(const DmaBuffer& buffer, size_t bytes);

  // Waits for the S2MM interrupt; returns the bytes received. DeviceError on timeout (naming the channel state)
  // or on an error bit of either channel (naming the address of the transfer). Acknowledges and re-enables the
  // interrupt.
  size_t WaitS2mm(std::chrono::microseconds timeout);
  // Checks that MM2S finished (Idle) without error: on a streaming accelerator that read its whole input it
  // finishes before S2MM does. A driver calls it once the IP's own status says the run was clean.
  void CheckMm2sDone();

  static std::string DescribeStatus(uint32_t status);
  size_t max_transfer_bytes() const { return (size_t{1} << options_.length_bits) - 1; }
  Device& device() { return device_; }

 private:
  // MM2S status seen: DeviceError on an error bit; Idle ends the transfer in flight.
  void NoteMm2s(uint32_t status);

  Device& device_;
  AxiDmaOptions options_;
  DmaRegion region_;
  uint64_t mm2s_address_ = 0, s2mm_address_ = 0;
  bool mm2s_busy_ = false;  // an MM2S transfer was started and not yet seen Idle
};

}  // namespace covis::drivers
