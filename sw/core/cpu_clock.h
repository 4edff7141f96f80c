#pragma once

#include <chrono>
#include <ctime>

namespace covis {

// CPU time of the whole process (all threads), as a std::chrono clock. Stage timings (SfM, recognition) use it
// instead of wall time because the machine is shared: CPU seconds do not grow when other processes compete for the
// cores.
struct ProcessCpuClock {
  using duration = std::chrono::nanoseconds;
  using rep = duration::rep;
  using period = duration::period;
  using time_point = std::chrono::time_point<ProcessCpuClock>;
  static constexpr bool is_steady = true;
  static time_point now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return time_point(duration(static_cast<rep>(ts.tv_sec) * 1000000000 + ts.tv_nsec));
  }
};

}  // namespace covis
