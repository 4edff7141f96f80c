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
#include <vector>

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

// What one kernel's calls ran on over an accelerator's life.
struct KernelUse {
  std::string kernel;
  std::string fabric;                 // the platform the fabric calls ran on ("board", "sim"); empty when none did
  int fabric_calls = 0;
  int software_calls = 0;
  int faults = 0;
  bool gave_up = false;               // in software for good after its faults
  std::string software_reason;        // why the last software call did not run on the fabric
  std::string last_fault;             // the last fault's DeviceError text

  // "ORB: sim, 160 calls", "matcher: software, 12 calls (--accel off)", "ORB: sim for 157 calls, software for 3
  // (fell back after 3 faults; last: ...)".
  std::string Describe() const;
  // What ran, in a word for a name: "sim", "software", "sim+software" (fell back part of the time), "" (not called).
  std::string Ran() const;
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

  // A fault of `kernel` (`what` the DeviceError's text). The kernel runs in software for good once its faults
  // reach options().max_faults, or at once when `cleared` is false (no reset cleared the PL, so retrying would
  // only wait for the same timeout). Returns the kernel's fault count.
  int RecordFault(const std::string& kernel, const std::string& what, bool cleared);
  // The test's shorthand: one fault no reset cleared.
  void MarkFaulted(const std::string& kernel) { RecordFault(kernel, "marked faulted", false); }
  bool Faulted(const std::string& kernel) const { return FaultCount(kernel) > 0; }
  int FaultCount(const std::string& kernel) const;
  // Whether `kernel` runs in software for good after its faults.
  bool GaveUp(const std::string& kernel) const;
  // Whether a fault falls back to software (options().FallsBack(); on a platform the caller gave: unless
  // on_fault is kFail).
  bool FallsBack() const;

  // What each kernel's calls ran on, for the reports (KernelFallback records every call).
  void RecordCall(const std::string& kernel, const std::string& backend, const std::string& software_reason);
  std::vector<KernelUse> Uses() const;

  // The reset after a device fault, most thorough first: the reset line, else the platform's fabric reset, else
  // the IP's own soft path (`soft_reset`, may be empty; `soft_reset_name` says what it does). Returns the phrase for
  // the warning ("PL reset (sim)", "no reset", ...). Never throws for a failing soft reset: the phrase says so.
  // `cleared` (optional) says whether the PL itself was reset (reset line or platform), after which the fabric may
  // be tried again.
  std::string ResetAfterFault(drivers::Platform* platform, const std::function<void()>& soft_reset,
                              const std::string& soft_reset_name, bool* cleared = nullptr);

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
  std::map<std::string, KernelUse> uses_;                            // by kernel
};

// An ORB + matcher front end named by what its kernels ran on over `accelerator`'s life (KernelUse::Ran):
// "covis::Orb(sim) + covis::Matcher(sim+software)"; a kernel never called is named by its software ("sw", "bf").
std::string FrontEndRan(const Accelerator& accelerator);

// The platform `options` selects for one device, owned by the caller (covis info, the cosimulation tools, tests
// that want a platform of their own); nullptr means software, with the reason in `why`. DeviceError when board
// was asked for explicitly and the device is absent.
std::unique_ptr<drivers::Platform> OpenPlatform(const AccelOptions& options, const std::string& device,
                                                const std::string& twin_top, std::string* why);

}  // namespace covis::accel
