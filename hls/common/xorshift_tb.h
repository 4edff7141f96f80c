#pragma once
// Test-data generator of the Vitis-style C-simulation testbenches (hls/<kernel>/*_tb.cc): xorshift32, so that the
// random stimuli are the same on every platform and toolchain (std:: engines' distributions are not).

#include <cstdint>

namespace covis::hls_tb {

inline uint32_t Next(uint32_t* state) {
  uint32_t x = *state;
  x ^= x << 13;
  x ^= x >> 17;
  x ^= x << 5;
  *state = x;
  return x;
}

}  // namespace covis::hls_tb
