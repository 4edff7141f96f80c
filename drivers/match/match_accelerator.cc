#include "drivers/match/match_accelerator.h"

#include <iostream>
#include <sstream>

#include "drivers/device/errors.h"

namespace covis::drivers {

MatchAccelerator::MatchAccelerator(const AccelOptions& options, const MatchDriverOptions& driver_options)
    : options_(options), driver_options_(driver_options) {
  options_.Check();
  driver_options_.timeout = options_.timeout;
  // The twin's DMA is built with the width its options name; a board's is the driver option's (PG021 default 23).
  if (options_.backend == AccelBackend::kSim) driver_options_.dma.length_bits = options_.sim.twin.dma_length_bits;
  driver_options_.Check();
  std::lock_guard<std::mutex> lock(mutex_);
  try {
    platform_ = OpenAccelPlatform(options_, driver_options_.accel_device, &software_reason_);
    if (platform_) driver_ = std::make_unique<MatchDriver>(*platform_, driver_options_);
  } catch (const DeviceError& e) {
    FailLocked(e.what());
  }
}

MatchAccelerator::~MatchAccelerator() = default;

void MatchAccelerator::Log(const std::string& line) const {
  if (options_.log) std::cerr << "covis: " << line << "\n";
}

void MatchAccelerator::FailLocked(const std::string& what) {
  const std::string reset = ResetAfterFault(
      options_, platform_.get(), driver_ ? std::function<void()>([this] { driver_->SoftReset(); }) : nullptr,
      "DMA soft reset");
  Log("warning: matcher accelerator failed: " + what + "; " + reset + "; the matcher runs in software from now on");
  driver_.reset();
  software_reason_ = "accelerator failed";
  fault_ = what;
  announced_ = true;  // the warning said which runs
}

std::optional<match::KnnResult> MatchAccelerator::Search(match::Metric metric, const match::DescriptorView& query,
                                                         const match::DescriptorView& train, int k,
                                                         uint64_t train_key, MatchRunStats* run, std::string* fault) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!driver_) return std::nullopt;
  try {
    match::KnnResult result = driver_->Search(metric, query, train, k, train_key);
    *run = driver_->last_run();
    if (!announced_) {
      if (run->clock_hz > 0) {
        Log("matcher ran on the " + platform_->name() + " accelerator (first call: twin " +
            std::to_string(run->cycles) + " cycles = " +
            std::to_string(static_cast<double>(run->cycles) / run->clock_hz * 1e3) +
            " ms simulated fabric time at " + std::to_string(static_cast<int>(run->clock_hz / 1e6)) +
            " MHz, transfers included; one twin for the whole process)");
      } else {
        Log("matcher ran on the " + platform_->name() + " accelerator");
      }
      announced_ = true;
    }
    return result;
  } catch (const DeviceError& e) {
    *fault = e.what();
    FailLocked(e.what());
    return std::nullopt;
  }
}

void MatchAccelerator::AnnounceSoftware() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (announced_) return;
  Log("matcher ran in software (" + software_reason_ + ")");
  announced_ = true;
}

bool MatchAccelerator::usable() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return driver_ != nullptr;
}

std::string MatchAccelerator::Name() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return driver_ ? platform_->name() : "software";
}

std::string MatchAccelerator::software_reason() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return software_reason_;
}

std::string MatchAccelerator::fault() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return fault_;
}

MatchDriver* MatchAccelerator::driver() {
  std::lock_guard<std::mutex> lock(mutex_);
  return driver_.get();
}

namespace {

// Every option that changes what the accelerator is or does. A reset line is a std::function: only whether there
// is one, and its type, can be compared. A field added to these structs must be added here too, or a program
// that changes only that field keeps the accelerator made with the old value.
std::string Fingerprint(const AccelOptions& o, const MatchDriverOptions& d) {
  std::ostringstream s;
  s.precision(17);
  const sim::DdrOptions& ddr = o.sim.twin.ddr;
  s << static_cast<int>(o.backend) << '|' << o.board.sysfs_root << '|' << o.board.dev_root << '|' << o.board.udmabuf
    << '|' << o.board.use_devmem << '|' << o.board.fake_irq_dir << '|' << o.sim.twin.top << '|'
    << o.sim.twin.clock_hz << '|' << o.sim.twin.dma_length_bits << '|' << ddr.base_address << '|' << ddr.size_bytes
    << '|' << ddr.read_latency_cycles << '|' << ddr.write_latency_cycles << '|' << ddr.bytes_per_cycle << '|'
    << ddr.max_outstanding << '|' << ddr.stall_ar << '|' << ddr.stall_r << '|' << ddr.stall_aw << '|' << ddr.stall_w
    << '|' << ddr.stall_b << '|' << ddr.stall_seed << '|' << o.sim.axi_timeout_cycles << '|'
    << (o.reset_line ? o.reset_line.target_type().name() : "-") << '|' << o.timeout.count() << '|' << o.log << '|'
    << d.accel_device << '|' << d.dma_device << '|' << d.dma.length_bits << '|' << d.dma.reset_timeout.count() << '|'
    << d.timeout.count() << '|' << d.max_tile_rows;
  return s.str();
}

struct ProcessSlot {
  std::mutex mutex;
  std::string fingerprint;
  std::shared_ptr<MatchAccelerator> accelerator;
  int made = 0;
};

ProcessSlot& Slot() {
  static ProcessSlot slot;
  return slot;
}

}  // namespace

std::shared_ptr<MatchAccelerator> ProcessMatchAccelerator(const AccelOptions& options,
                                                          const MatchDriverOptions& driver_options) {
  const std::string fingerprint = Fingerprint(options, driver_options);
  ProcessSlot& slot = Slot();
  std::lock_guard<std::mutex> lock(slot.mutex);
  if (!slot.accelerator || slot.fingerprint != fingerprint) {
    slot.accelerator.reset();  // one twin at a time: free the old one unless an engine still holds it
    slot.accelerator = std::make_shared<MatchAccelerator>(options, driver_options);
    slot.fingerprint = fingerprint;
    ++slot.made;
  }
  return slot.accelerator;
}

int ProcessMatchAcceleratorsMade() {
  ProcessSlot& slot = Slot();
  std::lock_guard<std::mutex> lock(slot.mutex);
  return slot.made;
}

}  // namespace covis::drivers
