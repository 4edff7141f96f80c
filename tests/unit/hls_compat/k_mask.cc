// ap_int.h has no kMask member: the all-ones value is written as ap_uint<W>(-1) or a constant of the kernel's.
#include "hls/common/hls_compat.h"
int main() { return static_cast<int>(ap_uint<8>::kMask); }
