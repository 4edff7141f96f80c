#include "drivers/match/accelerated_match.h"

#include <atomic>
#include <cstring>
#include <iostream>

#include "sw/core/error.h"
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
    : options_(options), driver_options_(driver_options) {
  options_.Check();
  driver_options_.timeout = options_.timeout;
  // The twin's DMA is built with the width its options name; a board's is the driver option's (PG021 default 23).
  if (options_.backend == AccelBackend::kSim) driver_options_.dma.length_bits = options_.sim.twin.dma_length_bits;
  driver_options_.Check();
  try {
    platform_ = OpenAccelPlatform(options_, driver_options_.accel_device, &software_reason_);
    if (platform_) driver_ = std::make_unique<MatchDriver>(*platform_, driver_options_);
  } catch (const DeviceError& e) {
    Fail(e.what());
  }
}

AcceleratedMatch::~AcceleratedMatch() = default;

std::string AcceleratedMatch::Name() const { return driver_ ? platform_->name() : "software"; }

bool AcceleratedMatch::Supports(match::Metric metric, int dims, int k) const {
  return MatchDriver::Supports(metric, dims, k);
}

void AcceleratedMatch::Log(const std::string& line) {
  if (options_.log) std::cerr << "covis: " << line << "\n";
}

void AcceleratedMatch::Fail(const std::string& what) {
  const std::string reset = ResetAfterFault(
      options_, platform_.get(), driver_ ? std::function<void()>([this] { driver_->SoftReset(); }) : nullptr,
      "DMA soft reset");
  Log("warning: matcher accelerator failed: " + what + "; " + reset + "; the matcher runs in software from now on");
  driver_.reset();
  software_reason_ = "accelerator failed";
  last_reason_ = what;
  announced_ = true;  // the warning said which runs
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
  if (driver_) {
    try {
      match::KnnResult result = driver_->Search(metric_, query, train, k, train_key_);
      last_backend_ = platform_->name();
      last_run_ = driver_->last_run();
      if (!announced_) {
        if (last_run_.clock_hz > 0) {
          Log("matcher ran on the " + last_backend_ + " accelerator (twin: " + std::to_string(last_run_.cycles) +
              " cycles = " + std::to_string(static_cast<double>(last_run_.cycles) / last_run_.clock_hz * 1e3) +
              " ms simulated fabric time at " + std::to_string(static_cast<int>(last_run_.clock_hz / 1e6)) +
              " MHz, transfers included)");
        } else {
          Log("matcher ran on the " + last_backend_ + " accelerator");
        }
        announced_ = true;
      }
      return result;
    } catch (const DeviceError& e) {
      Fail(e.what());
    }
  }
  match::KnnResult result = Software(query, k);
  last_backend_ = "software";
  if (!announced_) {
    Log("matcher ran in software (" + software_reason_ + ")");
    announced_ = true;
  }
  return result;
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
