#pragma once
// The bookkeeping every Accelerated* wrapper (FAST, ORB, matcher) shares around its driver: the one stderr line
// that says which backend ran (first call only), the warning + reset + switch to software after a device fault,
// and the reasons software ran. The wrapper keeps its driver and calls; this keeps the words the same everywhere.

#include <cstdint>
#include <functional>
#include <string>

#include "drivers/accel/accel.h"

namespace covis::drivers {

class AccelFallback {
 public:
  // `kernel` names the kernel in the log lines ("FAST ran on ...", "FAST accelerator failed"); `subject` is what
  // "runs in software from now on" ("FAST", "the matcher").
  AccelFallback(const AccelOptions& options, std::string kernel, std::string subject);

  // One "covis: <line>" on stderr unless AccelOptions::log is off.
  void Log(const std::string& line) const;

  // After a DeviceError: the reset ResetAfterFault picks (`soft_reset` may be empty), one warning naming `what` and
  // the reset, and software for every later call. The caller drops its driver afterwards.
  void Fail(Platform* platform, const std::function<void()>& soft_reset, const std::string& soft_reset_name,
            const std::string& what);

  // The first call's line: which accelerator ran and, from the twin (clock_hz > 0), its simulated fabric time.
  void AnnounceAccelerated(const std::string& backend, uint64_t cycles, double clock_hz);
  // The first call's line when software ran, with software_reason().
  void AnnounceSoftware();

  // Why software runs for the whole object ("no UIO device fast_accel", "accelerator failed", ...).
  const std::string& software_reason() const { return software_reason_; }
  std::string* mutable_software_reason() { return &software_reason_; }
  // Why the last call fell back (empty when it did not): BeginCall() clears it, Fail() sets it.
  const std::string& last_reason() const { return last_reason_; }
  void BeginCall() { last_reason_.clear(); }
  void set_last_reason(const std::string& reason) { last_reason_ = reason; }

 private:
  AccelOptions options_;
  std::string kernel_, subject_;
  bool announced_ = false;
  std::string software_reason_;
  std::string last_reason_;
};

}  // namespace covis::drivers
