// ap_int.h has no set_range: a range is written through range(hi, lo) = value.
#include "hls/common/hls_compat.h"
int main() {
  ap_uint<64> word = 0;
  word.set_range(63, 32, 5);
  return static_cast<int>(word.to_uint64() >> 32);
}
