#pragma once
// The matcher accelerator as one resource that several k-NN engines share: the platform (the PL twin or the
// board), the driver on it, the once-only log line and the state after a fault.
//
// Why shared: covis::Matcher makes a new engine on every train() (sw/match/matcher.cc), and a pipeline trains
// several times per frame. With an accelerator per engine the "sim" backend built, reset and announced a new
// Verilated PL every time, and the board backend reopened its UIO devices and DMA buffers. The engines that
// covis::Matcher creates through the registry (match_engine_registration.cc) therefore share the accelerator of
// the process (ProcessMatchAccelerator); an engine constructed with its own options still gets its own (tests
// inject faults into one twin without disturbing another).
//
// After a device fault the accelerator warns once, resets the PL (drivers/accel ResetAfterFault) and every engine
// that shares it runs in software from then on: a fabric that faulted once is not trusted again in this process.
// Thread-safe: the searches of the engines sharing it are serialised (one IP, one DMA).

#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "drivers/accel/accel.h"
#include "drivers/match/match_driver.h"
#include "sw/match/knn_types.h"

namespace covis::drivers {

class MatchAccelerator {
 public:
  // Opens the platform `options` selects and the driver on it; a DeviceError on the way is the first fault (a
  // warning, software from then on), not an exception: a missing matcher is a reason to run in software.
  // InputError for invalid options.
  MatchAccelerator(const AccelOptions& options, const MatchDriverOptions& driver_options);
  ~MatchAccelerator();
  MatchAccelerator(const MatchAccelerator&) = delete;
  MatchAccelerator& operator=(const MatchAccelerator&) = delete;

  // driver->Search under the lock, with `run` the driver's record of the call. nullopt when the accelerator is not
  // usable: before (see software_reason()) or because this call faulted (`fault` receives the DeviceError's text;
  // the warning and the reset are done). InputError for a request the IP does not take, as the driver throws it.
  std::optional<match::KnnResult> Search(match::Metric metric, const match::DescriptorView& query,
                                         const match::DescriptorView& train, int k, uint64_t train_key,
                                         MatchRunStats* run, std::string* fault);

  // The line that says the matcher runs in software and why, once per accelerator (nothing after a fault warning,
  // which said so already).
  void AnnounceSoftware();

  bool usable() const;
  // "board" / "sim" while usable, "software" afterwards.
  std::string Name() const;
  std::string software_reason() const;
  // The DeviceError text of the fault that stopped it (empty while usable, or when it never had a platform).
  std::string fault() const;
  const AccelOptions& options() const { return options_; }
  // For tests that reach through to the twin or the driver; the platform outlives a fault, the driver does not.
  Platform* platform() { return platform_.get(); }
  MatchDriver* driver();

 private:
  void Log(const std::string& line) const;
  void FailLocked(const std::string& what);

  const AccelOptions options_;
  MatchDriverOptions driver_options_;
  mutable std::mutex mutex_;
  std::unique_ptr<Platform> platform_;
  std::unique_ptr<MatchDriver> driver_;
  bool announced_ = false;
  std::string software_reason_;
  std::string fault_;
};

// The accelerator every registered engine of this process shares, for `options` (drivers::DefaultAccelOptions()
// with the backend set, as the registry's factories pass it). It is made on first use and lives until the end of
// the process; a call with options that differ from the current accelerator's (a program installed other
// defaults) replaces it for later callers, while engines that hold the old one keep it.
std::shared_ptr<MatchAccelerator> ProcessMatchAccelerator(const AccelOptions& options,
                                                          const MatchDriverOptions& driver_options = {});

// How many accelerators ProcessMatchAccelerator has made in this process (tests check the reuse with it).
int ProcessMatchAcceleratorsMade();

}  // namespace covis::drivers
