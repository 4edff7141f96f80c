#pragma once
// The one spelling of register values and addresses in covis messages: "0x" and lower-case hex digits,
// zero-padded to at least `min_digits` (8 by default: a 32-bit register reads as one in a log).
#include <cstdint>
#include <cstdio>
#include <string>

namespace covis {

inline std::string Hex(uint64_t value, int min_digits = 8) {
  char text[24];
  std::snprintf(text, sizeof(text), "0x%0*llx", min_digits, static_cast<unsigned long long>(value));
  return text;
}

}  // namespace covis
