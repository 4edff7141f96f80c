// The FAST IP's record stream as the host decodes it (drivers/fast/fast_records.h): FastCornerDecoder over any
// beats, and the corner checks the driver applies to every record the DMA wrote (IsValidFastCorner in raster order
// against FastMaxRecords). Input: a frame size, then 5-byte beats (4 data bytes, TLAST in bit 0 of the fifth).
#include <cstring>

#include "drivers/fast/fast_records.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;
using namespace covis::drivers;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 4) return 0;
  const uint32_t width = (data[0] | data[1] << 8) % 4097;
  const uint32_t height = (data[2] | data[3] << 8) % (kFastMaxHeight + 2);
  data += 4;
  size -= 4;

  FastCornerDecoder decoder;
  std::vector<FastRecord> valid;
  bool all_valid = true;
  for (size_t i = 0; i + 5 <= size; i += 5) {
    uint32_t beat;
    std::memcpy(&beat, data + i, 4);
    const bool last = data[i + 4] & 1;
    decoder.Push(beat, last);
    const FastRecord r = UnpackFastRecord(beat);
    Expect(PackFastRecord(r.x, r.y, r.score) == beat, "unpack then pack gives the record back");
    if (!IsFastTerminator(beat) && all_valid) {
      if (IsValidFastCorner(r, valid.empty() ? nullptr : &valid.back(), width, height)) {
        Expect(r.x >= 3 && r.y >= 3 && r.x + 3 < width && r.y + 3 < height && r.score >= 1, "a valid corner is inside");
        valid.push_back(r);
      } else {
        all_valid = false;
      }
    }
  }
  if (width > 0 && height > 0) {
    Expect(valid.size() + 1 <= FastMaxRecords(width, height), "valid corners fit the record buffer the driver sizes");
  }
  if (decoder.terminated()) {
    Expect(decoder.error().empty() && decoder.StreamError().empty(), "a terminated stream has no error");
  } else {
    Expect(!decoder.StreamError().empty(), "an unfinished stream says why");
  }
  return 0;
}
