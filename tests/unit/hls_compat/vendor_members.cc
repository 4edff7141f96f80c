// What the kernels use of ap_int.h and ap_axi_sdata.h, written as the vendor headers spell it: must compile.
#include "hls/common/hls_compat.h"

int main() {
  ap_uint<64> word = 0;
  word.range(63, 32) = 5;
  word(7, 0) = 3;
  word[8] = 1;
  const ap_uint<64> copy = word;
  const unsigned long long low = copy.range(31, 0) + copy(7, 0) + copy[8];
  ap_axiu<32, 1, 0, 0> beat;
  beat.data = static_cast<unsigned>(low);
  beat.keep = -1;
  beat.strb = -1;
  beat.last = 1;
  return beat.keep == 0xFu ? 0 : 1;
}
