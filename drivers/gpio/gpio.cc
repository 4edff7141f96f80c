#include "drivers/gpio/gpio.h"

#include <algorithm>
#include <stdexcept>
#include <thread>

#include "drivers/device/errors.h"

namespace covis::drivers::gpio {

void ResetLineOptions::Check() const {
  if (chip.empty()) throw InputError("GPIO reset line: no chip given (e.g. gpiochip0)");
  if (pulse.count() <= 0 || pulse > std::chrono::seconds(1)) {
    throw InputError("GPIO reset pulse " + std::to_string(pulse.count()) + " us must be in 1 us..1 s");
  }
  if (settle.count() < 0 || settle > std::chrono::seconds(1)) {
    throw InputError("GPIO reset settle time " + std::to_string(settle.count()) + " us must be in 0..1 s");
  }
}

ResetLine::ResetLine(std::unique_ptr<Chip> chip, const ResetLineOptions& options)
    : chip_(std::move(chip)),
      line_(chip_->RequestOutput(options.line, options.active_low, false, "covis-pl-reset")),
      options_(options) {}

void ResetLine::Pulse() {
  line_->Set(true);
  std::this_thread::sleep_for(options_.pulse);
  line_->Set(false);
  std::this_thread::sleep_for(options_.settle);
}

std::unique_ptr<ResetLine> OpenResetLine(const ResetLineOptions& options, const ChipOpener& open_chip) {
  options.Check();
  return std::make_unique<ResetLine>(open_chip(options.chip), options);
}

namespace {

// A fake line is usable while its chip is open; afterwards every use is counted, and a set or wait throws.
class FakeLine {
 protected:
  FakeLine(std::shared_ptr<FakeChip::Log> log, std::shared_ptr<const bool> chip_open, unsigned offset)
      : log_(std::move(log)), chip_open_(std::move(chip_open)), offset_(offset) {}
  ~FakeLine() {
    if (!*chip_open_) ++log_->uses_after_close;  // libgpiod: gpiod_line_release on a freed line
  }
  void RequireOpenChip(const char* what) const {
    if (*chip_open_) return;
    ++log_->uses_after_close;
    throw std::logic_error("fake GPIO line " + std::to_string(offset_) + " " + what +
                           " after its chip was closed (libgpiod 1.6 frees a chip's lines when it closes)");
  }
  std::shared_ptr<FakeChip::Log> log_;
  std::shared_ptr<const bool> chip_open_;
  unsigned offset_;
};

class FakeOutput final : public OutputLine, FakeLine {
 public:
  FakeOutput(std::shared_ptr<FakeChip::Log> log, std::shared_ptr<const bool> chip_open, unsigned offset, bool active_low)
      : FakeLine(std::move(log), std::move(chip_open), offset), active_low_(active_low) {}
  void Set(bool active) override {
    RequireOpenChip("set");
    log_->writes.push_back({offset_, active != active_low_});
  }

 private:
  bool active_low_;
};

class FakeInput final : public InputLine, FakeLine {
 public:
  FakeInput(std::shared_ptr<FakeChip::Log> log, std::shared_ptr<const bool> chip_open, unsigned offset)
      : FakeLine(std::move(log), std::move(chip_open), offset) {}
  bool WaitRisingEdge(std::chrono::microseconds timeout) override {
    RequireOpenChip("waited on");
    auto& pending = log_->pending;
    auto it = std::find(pending.begin(), pending.end(), offset_);
    if (it == pending.end()) {
      std::this_thread::sleep_for(timeout);
      return false;
    }
    pending.erase(it);
    return true;
  }
};

}  // namespace

FakeChip::~FakeChip() { *open_ = false; }

std::unique_ptr<OutputLine> FakeChip::RequestOutput(unsigned offset, bool active_low, bool initial,
                                                    const std::string& consumer) {
  if (offset >= lines_ || std::count(requested_.begin(), requested_.end(), offset)) {
    throw DeviceError("fake GPIO chip: line " + std::to_string(offset) + " for " + consumer + " does not exist or is busy");
  }
  requested_.push_back(offset);
  auto line = std::make_unique<FakeOutput>(log_, open_, offset, active_low);
  line->Set(initial);
  return line;
}

std::unique_ptr<InputLine> FakeChip::RequestRisingEdge(unsigned offset, const std::string& consumer) {
  if (offset >= lines_ || std::count(requested_.begin(), requested_.end(), offset)) {
    throw DeviceError("fake GPIO chip: line " + std::to_string(offset) + " for " + consumer + " does not exist or is busy");
  }
  requested_.push_back(offset);
  return std::make_unique<FakeInput>(log_, open_, offset);
}

void FakeChip::Raise(unsigned offset) { log_->pending.push_back(offset); }

}  // namespace covis::drivers::gpio
