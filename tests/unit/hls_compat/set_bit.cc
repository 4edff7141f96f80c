// ap_int.h has no set_bit: a bit is written through word[bit] = value.
#include "hls/common/hls_compat.h"
int main() {
  ap_uint<8> word = 0;
  word.set_bit(3, true);
  return word.to_int();
}
