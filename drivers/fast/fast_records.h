#pragma once
// The FAST accelerator's stream formats, written once for everything that talks to the IP: the driver (records
// the DMA wrote to memory), the twin harness and the HLS C-simulation runner (beats on the ports), the tests.
//
//   pixels in:    one 8-bit grey pixel per beat, raster order; TUSER = 1 on the frame's first pixel only,
//                 TLAST = 1 on the last pixel of every line.
//   records out:  one 32-bit record per kept corner, x[11:0] y[23:12] score[31:24], raster order, TLAST = 0;
//                 then exactly one terminator record (x = y = 4095, score 0) with TLAST = 1. A kept corner always
//                 has score >= 1 (a score-0 corner is never a strict 3x3 maximum), so the terminator is unambiguous.
// The synthesizable kernel packs its records itself (hls/fast/fast_types.h, FastPackCorner); this codec is the
// host's side of the same layout, and the tests hold the two to each other.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "regs/fast_regs.h"

namespace covis::drivers {

inline constexpr uint32_t kFastTerminatorRecord = regs::fast::kTerminatorRecord;
// Coordinates travel in 12-bit fields and 4095 marks the terminator: the tallest frame the IP takes.
inline constexpr uint32_t kFastMaxHeight = regs::fast::kMaxHeight;

// One corner record, unpacked.
struct FastRecord {
  uint32_t x = 0;
  uint32_t y = 0;
  uint32_t score = 0;

  friend bool operator==(const FastRecord&, const FastRecord&) = default;
};

uint32_t PackFastRecord(uint32_t x, uint32_t y, uint32_t score);
FastRecord UnpackFastRecord(uint32_t record);
inline bool IsFastTerminator(uint32_t record) { return record == kFastTerminatorRecord; }

// Whether `record` is a corner the IP can emit for a width x height frame right after `previous` (nullptr for the
// first record): inside the 3-pixel border, score >= 1, strictly after `previous` in raster order.
bool IsValidFastCorner(const FastRecord& record, const FastRecord* previous, uint32_t width, uint32_t height);

// The most records one width x height frame can produce, the terminator included: with 3x3 suppression no two
// kept corners touch, so at most one pixel in four is kept.
size_t FastMaxRecords(uint32_t width, uint32_t height);

// One beat of the pixel stream, as the AXI4-Stream port sees it.
struct FastPixel {
  uint8_t data = 0;
  bool user = false;  // TUSER: start of frame
  bool last = false;  // TLAST: end of line
};

// The beats of one frame: `height` rows of `width` pixels, rows `stride` bytes apart, framed as above.
std::vector<FastPixel> PackFastFrame(const uint8_t* pixels, size_t stride, uint32_t width, uint32_t height);

// Consumes the record stream one beat at a time (as a harness sees TDATA/TLAST on the port) and checks its
// framing: records with TLAST = 0, then exactly one terminator with TLAST = 1, then nothing.
class FastCornerDecoder {
 public:
  void Push(uint32_t data, bool last);
  // The records before the terminator, in stream order.
  const std::vector<FastRecord>& corners() const { return corners_; }
  // True once the terminator has been seen and nothing malformed came before or after it.
  bool terminated() const { return terminated_ && error_.empty(); }
  // What was malformed (empty when nothing was).
  const std::string& error() const { return error_; }
  // Why the stream is not a finished, well-formed one ("no terminator" when it merely stopped early); empty when
  // terminated().
  std::string StreamError() const;

 private:
  std::vector<FastRecord> corners_;
  bool terminated_ = false;
  std::string error_;
};

}  // namespace covis::drivers
