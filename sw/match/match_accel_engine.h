#pragma once
// covis::Matcher's accelerated engine: the exact k-NN on the matcher IP (match_accel on the board or in the twin,
// through drivers/match/match_driver.h), answered by the exact software engine (bf, bit-identical) whenever the
// fabric does not — --accel off, auto without the device, and after a device fault, which warns once, resets the
// PL and moves the matcher of every engine sharing the Accelerator to software (accel::KernelFallback).
// The records conversions below are the one bridge between the matcher's types and the IP's.

#include <memory>
#include <string>
#include <vector>

#include "drivers/match/match_driver.h"
#include "drivers/match/match_records.h"
#include "sw/accel/accelerator.h"
#include "sw/accel/kernel_fallback.h"
#include "sw/match/bf_engine.h"
#include "sw/match/knn_engine.h"

namespace covis::match {

// The matcher's place in the PL, in the words of its log lines.
accel::KernelSite MatcherSite();

class MatchAccelEngine final : public KnnEngine {
 public:
  // A null accelerator means software only. `driver` names the devices and, for tests, limits the tiles; its
  // timeout is the accelerator's (options().timeout), and in the twin its DMA width the twin's.
  explicit MatchAccelEngine(std::shared_ptr<accel::Accelerator> accelerator, const BfEngineOptions& bf = {},
                            const drivers::MatchDriverOptions& driver = {});
  ~MatchAccelEngine() override;

  // "board" or "sim" while the matcher runs on the fabric, "bf" once software answers.
  std::string Name() const override { return name_; }
  // Opens the platform (the twin is built here), so that Name() says where the searches will run.
  void SetTrain(Metric metric, const DescriptorView& train) override;
  // InputError for a request the IP does not take (Hamming above 32 bytes, ...) while the fabric is in use.
  KnnResult Search(const DescriptorView& query, int k) override;
  // backend of the last Search; on the fabric its clocks as the driver counted them (twin only), phase "core" =
  // the IP's CYCLES summed over the runs.
  AccelRunStats LastRunStats() const override;

  // For tests and tools: the driver's record of the last search on the fabric; where the last search ran and why
  // it fell back.
  const drivers::MatchRunStats& last_driver_run() const { return last_run_; }
  const accel::KernelFallback& fallback() const { return fallback_; }
  // The driver, made by the first search on the fabric (nullptr before).
  const drivers::MatchDriver* driver() const { return driver_.get(); }

 private:
  drivers::MatchDriver& DriverOn(drivers::Platform& platform);
  KnnResult OnFabric(drivers::Platform& platform, const DescriptorView& query, int k);
  KnnResult InSoftware(const DescriptorView& query, int k);
  void SettleName();

  accel::KernelFallback fallback_;
  BfEngineOptions bf_options_;
  drivers::MatchDriverOptions driver_options_;
  std::unique_ptr<drivers::MatchDriver> driver_;
  drivers::Platform* driver_platform_ = nullptr;
  int driver_faults_ = 0;  // fallback_.faults() when driver_ was opened
  std::unique_ptr<KnnEngine> software_;
  bool software_has_train_ = false;
  Metric metric_ = Metric::kHamming;
  int rows_ = 0, dims_ = 0;
  std::vector<uint8_t> train_;
  uint64_t train_key_ = 0;
  std::string name_ = "bf";
  drivers::MatchRunStats last_run_;
};

// The IP's records of the matcher's types, and back.
drivers::match::Metric ToRecords(Metric metric);
drivers::match::ByteRows ToRecords(const DescriptorView& view);
KnnResult FromRecords(const drivers::match::NeighbourLists& lists);

}  // namespace covis::match
