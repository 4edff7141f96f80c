#include "drivers/match/accelerated_match.h"

#include <atomic>
#include <cstring>

#include "drivers/device/errors.h"
#include "sw/match/bf_engine.h"

namespace covis::drivers {

namespace {
// Train keys are unique in the process, so a driver never mistakes one engine's train set for another's.
uint64_t NextTrainKey() {
  static std::atomic<uint64_t> next{1};
  return next.fetch_add(1);
}
}  // namespace

AcceleratedMatch::AcceleratedMatch(const AccelOptions& options, const MatchDriverOptions& driver_options)
    : AcceleratedMatch(std::make_shared<MatchAccelerator>(options, driver_options)) {}

AcceleratedMatch::AcceleratedMatch(std::shared_ptr<MatchAccelerator> accelerator)
    : accelerator_(std::move(accelerator)) {
  if (!accelerator_) throw InputError("AcceleratedMatch: no accelerator given");
  last_reason_ = accelerator_->fault();
}

AcceleratedMatch::~AcceleratedMatch() = default;

std::string AcceleratedMatch::Name() const { return accelerator_->Name(); }

bool AcceleratedMatch::Supports(match::Metric metric, int dims, int k) const {
  return MatchDriver::Supports(metric, dims, k);
}

void AcceleratedMatch::SetTrain(match::Metric metric, const match::DescriptorView& train) {
  if (train.rows > 0 && !Supports(metric, train.dims, 1)) {
    throw InputError("matcher accelerator: " + std::to_string(train.dims) + "-byte descriptors are not supported for " +
                     (metric == match::Metric::kHamming ? "Hamming (1..32 bytes)" : "squared L2 (1..352 bytes)"));
  }
  metric_ = metric;
  rows_ = train.rows;
  dims_ = train.dims;
  train_.resize(static_cast<size_t>(train.rows) * train.dims);
  for (int r = 0; r < train.rows; ++r) {
    std::memcpy(&train_[static_cast<size_t>(r) * train.dims], train.Row(r), static_cast<size_t>(train.dims));
  }
  train_key_ = NextTrainKey();
  software_has_train_ = false;
}

match::KnnResult AcceleratedMatch::Software(const match::DescriptorView& query, int k) {
  if (!software_) software_ = match::CreateBfEngine();
  if (!software_has_train_) {
    software_->SetTrain(metric_, match::DescriptorView{train_.data(), rows_, dims_, static_cast<size_t>(dims_)});
    software_has_train_ = true;
  }
  return software_->Search(query, k);
}

match::KnnResult AcceleratedMatch::Search(const match::DescriptorView& query, int k) {
  last_reason_.clear();
  last_run_ = MatchRunStats{};
  const match::DescriptorView train{train_.data(), rows_, dims_, static_cast<size_t>(dims_)};
  std::optional<match::KnnResult> result =
      accelerator_->Search(metric_, query, train, k, train_key_, &last_run_, &last_reason_);
  if (result) {
    last_backend_ = accelerator_->platform()->name();
    return std::move(*result);
  }
  last_run_ = MatchRunStats{};
  last_backend_ = "software";
  accelerator_->AnnounceSoftware();
  return Software(query, k);
}

AccelRunStats AcceleratedMatch::LastRunStats() const {
  AccelRunStats s;
  s.backend = last_backend_;
  if (last_backend_ != "software") {
    s.fabric_cycles = last_run_.cycles;
    s.clock_hz = last_run_.clock_hz;
    if (last_run_.clock_hz > 0) s.phases.emplace_back("core", last_run_.core_cycles);
  }
  return s;
}

}  // namespace covis::drivers
