#pragma once
// Exact k-NN that runs on the matcher accelerator when it can and in software (the bf engine) otherwise, with
// identical results; a covis::match::KnnEngine, so covis::Matcher uses it as its "board" and "sim" engines
// (match_engine_registration.cc). Backend per AccelOptions (drivers/accel/accel.h). One log line (stderr) says which
// ran, the first time; a device fault prints a warning, resets the PL (reset line, else platform reset, else the
// DMA's soft reset) and the call — and every later call of this object — runs in software.

#include <memory>
#include <string>
#include <vector>

#include "drivers/accel/accel.h"
#include "drivers/match/match_accelerator.h"
#include "drivers/match/match_driver.h"
#include "sw/match/knn_engine.h"

namespace covis::drivers {

class AcceleratedMatch : public match::KnnEngine {
 public:
  // On an accelerator of its own.
  explicit AcceleratedMatch(const AccelOptions& options, const MatchDriverOptions& driver_options = {});
  // On a shared one (ProcessMatchAccelerator); InputError when it is null.
  explicit AcceleratedMatch(std::shared_ptr<MatchAccelerator> accelerator);
  ~AcceleratedMatch() override;

  // "board" or "sim" while the accelerator is in use, "software" once it is not.
  std::string Name() const override;
  // The accelerator's range (Hamming 1..32 bytes, L2 1..352, k 1..4), so that covis::Matcher's auto can pick
  // another engine instead of failing half-way.
  bool Supports(match::Metric metric, int dims, int k) const override;
  void SetTrain(match::Metric metric, const match::DescriptorView& train) override;
  match::KnnResult Search(const match::DescriptorView& query, int k) override;
  // backend "board" / "sim" / "software" of the last Search; twin: every fabric clock of the call at the twin's
  // clock, phase "core" = the IP's CYCLES summed over the runs.
  AccelRunStats LastRunStats() const override;

  // "board", "sim" or "software" for the last call, and why it fell back (empty when it did not).
  const std::string& last_backend() const { return last_backend_; }
  const std::string& last_fallback_reason() const { return last_reason_; }
  const MatchRunStats& last_run() const { return last_run_; }
  Platform* platform() { return accelerator_->platform(); }
  MatchDriver* driver() { return accelerator_->driver(); }
  const std::shared_ptr<MatchAccelerator>& accelerator() const { return accelerator_; }

 private:
  match::KnnResult Software(const match::DescriptorView& query, int k);

  std::shared_ptr<MatchAccelerator> accelerator_;
  std::unique_ptr<match::KnnEngine> software_;
  bool software_has_train_ = false;
  match::Metric metric_ = match::Metric::kHamming;
  int rows_ = 0, dims_ = 0;
  std::vector<uint8_t> train_;
  uint64_t train_key_ = 0;
  std::string last_backend_ = "software";
  std::string last_reason_;
  MatchRunStats last_run_;
};

}  // namespace covis::drivers
