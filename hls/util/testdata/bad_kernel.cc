// Fixture for check_synthesizable.py: every marked line must be reported (and nothing else); the test
// hls_check_synthesizable_fixture expects exactly 8 violations in this file.
#include <vector>  // violation 1

int Fib(int n) { return n < 2 ? n : Fib(n - 1) + Fib(n - 2); }  // violation 2 (one report per function)

void bad_accel(int* out, int n) {
  int* scratch = new int[n];  // violation 3
  std::vector<int> v;         // violation 4
  for (;;) {                  // violation 5
    if (n-- == 0) break;
  }
  if (n < -5) throw n;  // violation 6
  delete[] scratch;     // violation 7
  while (n < 0) ++n;    // violation 8: no trip count
  out[0] = static_cast<int>(v.size());
}
