#include "drivers/gpio/gpio.h"

#include <algorithm>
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

ResetLine::ResetLine(std::unique_ptr<OutputLine> line, const ResetLineOptions& options)
    : line_(std::move(line)), options_(options) {}

void ResetLine::Pulse() {
  line_->Set(true);
  std::this_thread::sleep_for(options_.pulse);
  line_->Set(false);
  std::this_thread::sleep_for(options_.settle);
}

std::unique_ptr<ResetLine> OpenResetLine(const ResetLineOptions& options) {
  options.Check();
  auto chip = OpenChip(options.chip);
  auto line = chip->RequestOutput(options.line, options.active_low, false, "covis-pl-reset");
  return std::make_unique<ResetLine>(std::move(line), options);
}

namespace {

class FakeOutput final : public OutputLine {
 public:
  FakeOutput(std::shared_ptr<std::vector<FakeChip::Event>> writes, unsigned offset, bool active_low)
      : writes_(std::move(writes)), offset_(offset), active_low_(active_low) {}
  void Set(bool active) override { writes_->push_back({offset_, active != active_low_}); }

 private:
  std::shared_ptr<std::vector<FakeChip::Event>> writes_;
  unsigned offset_;
  bool active_low_;
};

class FakeInput final : public InputLine {
 public:
  FakeInput(std::shared_ptr<std::vector<unsigned>> pending, unsigned offset) : pending_(std::move(pending)), offset_(offset) {}
  bool WaitRisingEdge(std::chrono::microseconds timeout) override {
    auto it = std::find(pending_->begin(), pending_->end(), offset_);
    if (it == pending_->end()) {
      std::this_thread::sleep_for(timeout);
      return false;
    }
    pending_->erase(it);
    return true;
  }

 private:
  std::shared_ptr<std::vector<unsigned>> pending_;
  unsigned offset_;
};

}  // namespace

std::unique_ptr<OutputLine> FakeChip::RequestOutput(unsigned offset, bool active_low, bool initial,
                                                    const std::string& consumer) {
  if (offset >= lines_ || std::count(requested_.begin(), requested_.end(), offset)) {
    throw DeviceError("fake GPIO chip: line " + std::to_string(offset) + " for " + consumer + " does not exist or is busy");
  }
  requested_.push_back(offset);
  auto line = std::make_unique<FakeOutput>(writes_, offset, active_low);
  line->Set(initial);
  return line;
}

std::unique_ptr<InputLine> FakeChip::RequestRisingEdge(unsigned offset, const std::string& consumer) {
  if (offset >= lines_ || std::count(requested_.begin(), requested_.end(), offset)) {
    throw DeviceError("fake GPIO chip: line " + std::to_string(offset) + " for " + consumer + " does not exist or is busy");
  }
  requested_.push_back(offset);
  return std::make_unique<FakeInput>(pending_, offset);
}

void FakeChip::Raise(unsigned offset) { pending_->push_back(offset); }

}  // namespace covis::drivers::gpio
