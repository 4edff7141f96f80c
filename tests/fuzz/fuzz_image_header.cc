// covis::ImageHeaderSize, covis's own reader of PNG / JPEG / BMP / PNM headers (run before OpenCV decodes
// anything): any bytes give a size with both sides in 0..2^30, no size (another format), or an InputError.
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = covis::fuzz::WriteScratch("image", covis::fuzz::AsText(data, size));
  try {
    if (const auto header = covis::ImageHeaderSize(path)) {
      Expect(header->width >= 0 && header->width <= (1 << 30), "width in 0..2^30");
      Expect(header->height >= 0 && header->height <= (1 << 30), "height in 0..2^30");
    }
  } catch (const covis::InputError&) {
  }
  return 0;
}
