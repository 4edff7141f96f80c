// covis::TextFileReader, the bounded line reader under every text parser: its limits hold on any bytes (no line
// past max_line, nothing read past max_bytes, no line end inside a line) and it fails only with InputError.
#include <string>

#include "sw/core/error.h"
#include "sw/core/text_file.h"
#include "tests/fuzz/fuzz_support.h"

using covis::fuzz::Expect;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  // The first two bytes pick small limits, so that the fuzzer reaches both refusals with short inputs.
  covis::TextLimits limits;
  limits.max_line = 1 + data[0] % 64;
  limits.max_bytes = 1 + data[1] * 16u;
  const std::string_view text = covis::fuzz::AsText(data + 2, size - 2);
  const auto path = covis::fuzz::WriteScratch("lines.txt", text);
  try {
    covis::TextFileReader in(path, "fuzz file", limits);
    std::string line;
    int lines = 0;
    while (in.ReadLine(line)) {
      ++lines;
      Expect(in.line_number() == lines, "line_number counts the lines returned");
      Expect(line.size() <= limits.max_line, "a line within max_line");
      Expect(line.find('\n') == std::string::npos, "no line end inside a line");
      Expect(in.bytes_read() <= limits.max_bytes && in.bytes_read() <= text.size(), "bytes_read within the limits");
      if (line == "BIN") {
        char bytes[8];
        const size_t before = in.bytes_read();
        const bool whole = in.ReadBytes(bytes, sizeof(bytes));
        Expect(in.bytes_read() <= text.size(), "ReadBytes stays inside the file");
        Expect(whole == (in.bytes_read() == before + sizeof(bytes)), "ReadBytes reports a short read");
      }
    }
  } catch (const covis::InputError&) {
  }
  return 0;
}
