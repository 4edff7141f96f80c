#pragma once
// The one way from the vision library to the programmable logic. An Accelerator owns the platforms its options
// select — the board (one UIO platform, so every kernel shares one DMA memory and its allocator) or the twin (one
// Verilated PL per top) — and the fault state of each kernel. Every kernel engine made from the same Accelerator
// shares them: a pipeline makes one and hands it to its ORB and matcher factories.
//
// Kernel engines do not use it directly but through KernelFallback (kernel_fallback.h), which is the one place the
// fallback to software after a fault is written.

#include <map>
#include <memory>
#include <mutex>
#include <string>

#include "drivers/device/device.h"
#include "sw/accel/accel_options.h"

namespace covis::accel {

// Where one kernel's IP lives: its control device (the UIO name on the board) and the twin's PL top that has it.
struct KernelSite {
  std::string kernel;    // how log lines name the kernel: "FAST", "ORB", "matcher"
  std::string subject;   // what "runs in software from now on": "FAST", "ORB extraction", "the matcher"
  std::string device;    // "fast_accel", "orb_level_accel", "match_accel"
  std::string twin_top;  // "fast", "orb", "match"
};

class Accelerator {
 public:
  // InputError for invalid options. Nothing is opened yet: a platform is opened when a kernel first asks for it.
  static std::shared_ptr<Accelerator> Create(const AccelOptions& options);
  // An accelerator whose every kernel runs on `platform`, one the caller made (a test double, a platform wrapped to
  // inject faults); options.backend is not used, the rest (timeout, reset line, log) is.
  static std::shared_ptr<Accelerator> OnPlatform(std::unique_ptr<drivers::Platform> platform,
                                                 const AccelOptions& options);
  ~Accelerator();
  Accelerator(const Accelerator&) = delete;
  Accelerator& operator=(const Accelerator&) = delete;

  const AccelOptions& options() const { return options_; }

  // The platform `site`'s driver runs on, opened on first use and shared afterwards; nullptr when the kernel runs
  // in software (off, auto without the device, or after a fault of that kernel), with the reason in `why`.
  // DeviceError when board was asked for explicitly and the device is absent.
  drivers::Platform* PlatformFor(const KernelSite& site, std::string* why);

  // A kernel that faulted once is not trusted again by any engine sharing this accelerator.
  void MarkFaulted(const std::string& kernel);
  bool Faulted(const std::string& kernel) const;
  int FaultCount(const std::string& kernel) const;

  // The reset after a device fault, most thorough first: the reset line, else the platform's fabric reset, else
  // the IP's own soft path (`soft_reset`, may be empty; `soft_reset_name` says what it does). Returns the phrase for
  // the warning ("PL reset (sim)", "no reset", ...). Never throws for a failing soft reset: the phrase says so.
  std::string ResetAfterFault(drivers::Platform* platform, const std::function<void()>& soft_reset,
                              const std::string& soft_reset_name);

  // Serialises calls into the fabric: one register window, one DMA memory, one twin.
  std::recursive_mutex& fabric_mutex() { return fabric_mutex_; }

  // The platform already opened for `site` (nullptr when none), for tools and tests that reach through to the twin.
  drivers::Platform* OpenedPlatform(const KernelSite& site) const;

 private:
  explicit Accelerator(const AccelOptions& options);
  std::string TwinTop(const KernelSite& site) const;

  const AccelOptions options_;
  mutable std::mutex mutex_;
  std::recursive_mutex fabric_mutex_;
  std::unique_ptr<drivers::Platform> board_;
  std::unique_ptr<drivers::Platform> given_;  // OnPlatform's
  std::map<std::string, std::unique_ptr<drivers::Platform>> twins_;  // by PL top
  std::map<std::string, int> faults_;                                // by kernel
};

// The platform `options` selects for one device, owned by the caller (covis info, the cosimulation tools, tests
// that want a platform of their own); nullptr means software, with the reason in `why`. DeviceError when board
// was asked for explicitly and the device is absent.
std::unique_ptr<drivers::Platform> OpenPlatform(const AccelOptions& options, const std::string& device,
                                                const std::string& twin_top, std::string* why);

}  // namespace covis::accel
