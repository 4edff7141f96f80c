#include "sw/match/match_accel_engine.h"

#include <cstring>
#include <utility>

#include "sw/core/error.h"
#include "sw/match/knn_golden.h"
#include "sw/match/matcher.h"

namespace covis::match {

namespace records = drivers::match;

// The matcher's k range is the IP's: a Matcher never asks the fabric for a k it refuses.
static_assert(kMaxK == records::kMaxK, "sw/match/knn_types.h kMaxK must equal the IP's (hw/ip/match regs)");
static_assert(kMaxL2Dims == records::kMaxL2Dims, "sw/match/knn_types.h kMaxL2Dims must equal the IP's");
static_assert(kNoNeighbour == records::kNoTrain && kNoDistance == records::kNoDistance,
              "a slot without neighbour reads the same in both");

accel::KernelSite MatcherSite() { return {"matcher", "the matcher", "match_accel", "match"}; }

records::Metric ToRecords(Metric metric) {
  return metric == Metric::kHamming ? records::Metric::kHamming : records::Metric::kSquaredL2;
}

records::ByteRows ToRecords(const DescriptorView& view) {
  return records::ByteRows{view.data, view.rows, view.dims, view.stride};
}

KnnResult FromRecords(const records::NeighbourLists& lists) {
  KnnResult result(lists.k, lists.queries);
  for (size_t i = 0; i < lists.entries.size(); ++i) {
    result.entries[i] = KnnEntry{lists.entries[i].train, lists.entries[i].distance};
  }
  return result;
}

MatchAccelEngine::MatchAccelEngine(std::shared_ptr<accel::Accelerator> accelerator, const BfEngineOptions& bf,
                                   const drivers::MatchDriverOptions& driver)
    : fallback_(std::move(accelerator), MatcherSite()), bf_options_(bf), driver_options_(driver) {
  bf_options_.Check();
  if (const auto& a = fallback_.accelerator()) {
    driver_options_.timeout = a->options().timeout;
    // The twin's DMA is built with the width its options name; a board's is the driver option's (PG021 default 23).
    if (a->options().backend == accel::Backend::kSim) driver_options_.dma.length_bits = a->options().sim.twin.dma_length_bits;
  }
  driver_options_.Check();
}

MatchAccelEngine::~MatchAccelEngine() = default;

void MatchAccelEngine::SettleName() {
  drivers::Platform* platform = fallback_.Platform();
  name_ = platform ? platform->name() : "bf";
}

void MatchAccelEngine::SetTrain(Metric metric, const DescriptorView& train) {
  if (train.rows > 0) CheckDims(metric, train.dims, "train descriptors");
  metric_ = metric;
  rows_ = train.rows;
  dims_ = train.dims;
  train_.resize(static_cast<size_t>(train.rows) * train.dims);
  for (int r = 0; r < train.rows; ++r) {
    std::memcpy(&train_[static_cast<size_t>(r) * train.dims], train.Row(r), static_cast<size_t>(train.dims));
  }
  train_key_ = drivers::MatchDriver::NewTrainKey();
  software_has_train_ = false;
  SettleName();
}

drivers::MatchDriver& MatchAccelEngine::DriverOn(drivers::Platform& platform) {
  // A new driver on a new platform, and after a fault: the PL was reset since this one was opened.
  if (!driver_ || driver_platform_ != &platform || driver_faults_ != fallback_.faults()) {
    driver_.reset();
    driver_faults_ = fallback_.faults();
    driver_ = std::make_unique<drivers::MatchDriver>(platform, driver_options_);
    driver_platform_ = &platform;
    fallback_.set_soft_reset([this] { driver_->SoftReset(); }, "DMA soft reset");
  }
  return *driver_;
}

KnnResult MatchAccelEngine::OnFabric(drivers::Platform& platform, const DescriptorView& query, int k) {
  drivers::MatchDriver& driver = DriverOn(platform);
  const DescriptorView train{train_.data(), rows_, dims_, static_cast<size_t>(dims_)};
  KnnResult result = FromRecords(driver.Search(ToRecords(metric_), ToRecords(query), ToRecords(train), k, train_key_));
  last_run_ = driver.last_run();
  return result;
}

KnnResult MatchAccelEngine::InSoftware(const DescriptorView& query, int k) {
  if (!software_) software_ = CreateBfEngine(bf_options_);
  if (!software_has_train_) {
    software_->SetTrain(metric_, DescriptorView{train_.data(), rows_, dims_, static_cast<size_t>(dims_)});
    software_has_train_ = true;
  }
  return software_->Search(query, k);
}

KnnResult MatchAccelEngine::Search(const DescriptorView& query, int k) {
  last_run_ = drivers::MatchRunStats{};
  KnnResult result = fallback_.Run([&](drivers::Platform& platform) { return OnFabric(platform, query, k); },
                                   [&] { return InSoftware(query, k); });
  name_ = fallback_.last_backend() == "software" ? "bf" : fallback_.last_backend();
  return result;
}

AccelRunStats MatchAccelEngine::LastRunStats() const {
  AccelRunStats s;
  s.backend = fallback_.last_backend();
  if (s.ran_on_fabric()) {
    s.fabric_cycles = last_run_.cycles;
    s.clock_hz = last_run_.clock_hz;
    if (last_run_.clock_hz > 0) s.phases.emplace_back("core", last_run_.core_cycles);
  }
  return s;
}

std::unique_ptr<KnnEngine> KnnEngine::Create(const MatcherOptions& options,
                                             std::shared_ptr<accel::Accelerator> accelerator) {
  options.Check();
  if (options.accel.backend == accel::Backend::kOff) return CreateBfEngine(options.bf);
  if (!accelerator) accelerator = accel::Accelerator::Create(options.accel);
  return std::make_unique<MatchAccelEngine>(std::move(accelerator), options.bf);
}

}  // namespace covis::match
