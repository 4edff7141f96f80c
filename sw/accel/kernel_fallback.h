#pragma once
// The fallback every accelerated kernel engine (FAST, ORB, the matcher) uses, written once: run on the fabric
// when the kernel's platform is there, in the software model otherwise, and after a DeviceError reset the PL and
// either fall back (--accel auto: warn, answer the call in software, and after options.max_faults faults run that
// kernel in software from then on in every engine sharing the Accelerator) or rethrow it (board, sim). The engine keeps
// its driver and says how to call it; this keeps the decisions and the words the same for every kernel.
//
//   KernelFallback fallback(accelerator, {"FAST", "FAST", "fast_accel", "fast"});
//   corners = fallback.Run([&](drivers::Platform& p) { return Driver(p).Detect(...); },
//                          [&] { return DetectFast(...); });

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "sw/accel/accelerator.h"
#include "sw/core/accel_stats.h"
#include "sw/core/error.h"

namespace covis::accel {

class KernelFallback {
 public:
  // A null accelerator means software only (as --accel off).
  KernelFallback(std::shared_ptr<Accelerator> accelerator, KernelSite site);

  // `on_fabric(platform)` under the fabric lock when the kernel's platform is usable, else `in_software()`; a
  // DeviceError thrown by `on_fabric` (or by opening the platform) is the fault above: `in_software()` answers
  // the call when the accelerator falls back, else a DeviceError naming the kernel and the reset leaves. InputError
  // passes through: bad input is bad on every backend. Every call is recorded (Accelerator::Uses).
  template <class Fabric, class Software>
  auto Run(Fabric&& on_fabric, Software&& in_software) -> decltype(in_software()) {
    last_reason_.clear();
    if (drivers::Platform* platform = Platform()) {
      try {
        std::lock_guard<std::recursive_mutex> lock(accelerator_->fabric_mutex());
        const uint64_t before = FabricCycles(*platform);
        auto result = on_fabric(*platform);
        last_backend_ = platform->name();
        last_cycles_ = FabricCycles(*platform) - before;
        Announce(*platform);
        Record();
        return result;
      } catch (const DeviceError& e) {
        Fail(platform, e.what());
      }
    }
    last_backend_ = "software";
    last_cycles_ = 0;
    AnnounceSoftware();
    Record();
    return in_software();
  }

  // The IP's own reset path, used after a fault when neither the reset line nor the platform can reset the PL.
  void set_soft_reset(std::function<void()> soft_reset, std::string name);

  // The kernel's platform, opened on first use; nullptr when software runs (software_reason() says why). A
  // DeviceError on the way (board asked for and absent) is rethrown when the accelerator does not fall back, and
  // the first fault otherwise.
  drivers::Platform* Platform();

  // "board", "sim" or "software" for the last Run.
  const std::string& last_backend() const { return last_backend_; }
  // Why the last Run fell back (empty when it did not).
  const std::string& last_reason() const { return last_reason_; }
  // Why software runs for this kernel ("--accel off", "no UIO device ...", "accelerator failed").
  const std::string& software_reason() const { return software_reason_; }
  // The twin's clocks of the last Run (zero on the board and in software), and their rate.
  uint64_t last_cycles() const { return last_cycles_; }
  double clock_hz() const;
  // The record every kernel reports: backend, cycles and clock of the last Run (phases are the engine's to add).
  AccelRunStats LastRun() const;

  const std::shared_ptr<Accelerator>& accelerator() const { return accelerator_; }
  // The kernel's faults so far (shared by every engine of the accelerator). A driver opened before the last one
  // knows a PL that has been reset since: the engine opens a new one.
  int faults() const { return accelerator_ ? accelerator_->FaultCount(site_.kernel) : 0; }
  const KernelSite& site() const { return site_; }

 private:
  static uint64_t FabricCycles(const drivers::Platform& platform);
  void Log(const std::string& line) const;
  void Fail(drivers::Platform* platform, const std::string& what);
  void Record();
  void Announce(const drivers::Platform& platform);
  void AnnounceSoftware();

  std::shared_ptr<Accelerator> accelerator_;
  KernelSite site_;
  std::function<void()> soft_reset_;
  std::string soft_reset_name_;
  bool announced_ = false;
  std::string software_reason_;
  std::string last_backend_ = "software";
  std::string last_reason_;
  uint64_t last_cycles_ = 0;
};

}  // namespace covis::accel
