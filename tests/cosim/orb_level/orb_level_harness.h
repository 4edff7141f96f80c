#pragma once
// Test harness of the standalone orb_level_accel RTL: the Verilated IP with its AXI4-Lite port driven from C++
// and its AXI4 master on a DdrModel (sim/pl/ddr_model.h, with its seeded random stalls when asked). RunLevel
// programs one level pass exactly as the driver does (register offsets from the generated header), waits for the
// interrupt with a cycle limit and reads the results back from the model's memory.

#include <cstdint>
#include <memory>
#include <vector>

#include <opencv2/core.hpp>

#include "sim/pl/ddr_model.h"
#include "sw/fast/fast9.h"

namespace covis::test {

struct OrbLevelRun {
  // Arguments (addresses are filled by RunLevel from its own layout unless set).
  cv::Mat level;                   // CV_8UC1, the level-k image uploaded to src
  int threshold = 20;
  int edge = 31;
  uint32_t corner_capacity = 1u << 16;
  cv::Size next_size;              // (0, 0) = no resize
  std::vector<uint32_t> coefs;     // next_size.width + next_size.height words
  // Raw register overrides for error tests (0 = RunLevel's value).
  uint32_t src_addr_offset = 0;    // added to the src address (misalignment tests)
  int width_override = -1;         // written instead of level.cols when >= 0
};

struct OrbLevelResult {
  bool irq = false;                // the interrupt came within the cycle limit
  uint32_t status = 0;
  uint32_t corner_count = 0;
  uint32_t cycles = 0;             // the IP's CYCLES register
  uint64_t harness_cycles = 0;     // start write to interrupt, as the twin counts
  std::vector<FastCorner> corners; // min(count, capacity) records read back
  cv::Mat blur;                    // level-sized
  cv::Mat next;                    // next_size (empty without resize)
  uint64_t bytes_read = 0, bytes_written = 0;
};

class OrbLevelHarness {
 public:
  explicit OrbLevelHarness(const sim::DdrOptions& ddr);
  ~OrbLevelHarness();

  // One pass; the memory layout puts src, blur, next, corners and coefficients in separate 4 KiB-aligned regions
  // with strides that are not the row length, so stride handling is exercised.
  OrbLevelResult RunLevel(const OrbLevelRun& run, uint64_t max_cycles = 50'000'000);

  uint32_t ReadReg(uint32_t offset);
  void WriteReg(uint32_t offset, uint32_t value);
  sim::DdrModel& ddr() { return *ddr_; }

  // Bus addresses of the regions RunLevel uses (for fault-injection ranges).
  static constexpr uint32_t kSrc = 0x1000'0000, kBlur = 0x1100'0000, kNext = 0x1200'0000;
  static constexpr uint32_t kCorners = 0x1300'0000, kCoefs = 0x1380'0000;

 private:
  struct Model;
  void Tick();
  std::unique_ptr<Model> model_;
  std::unique_ptr<sim::DdrModel> ddr_;
  uint64_t cycles_ = 0;
};

// Row stride used for a region of `width` pixels: rounded up to 8 and one extra word, so it is never the width.
inline uint32_t HarnessStride(int width) { return static_cast<uint32_t>(((width + 7) & ~7) + 8); }

}  // namespace covis::test
