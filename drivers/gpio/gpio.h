#pragma once
// GPIO lines next to the accelerators: the PL reset line (a PS EMIO output wired to the IPs' reset), a done /
// interrupt line (input, rising edge), a status LED or camera trigger (output). Behind an interface so that the
// drivers are tested with a fake; the real backend is libgpiod 1.6 (gpiod_backend.cc).

#include <chrono>
#include <memory>
#include <string>
#include <vector>

namespace covis::drivers::gpio {

class OutputLine {
 public:
  virtual ~OutputLine() = default;
  virtual void Set(bool active) = 0;  // logical level; active-low is handled by the line's request
};

class InputLine {
 public:
  virtual ~InputLine() = default;
  // True when a rising edge came within `timeout`; false on timeout. Never blocks longer.
  virtual bool WaitRisingEdge(std::chrono::microseconds timeout) = 0;
};

class Chip {
 public:
  virtual ~Chip() = default;
  virtual std::string name() const = 0;
  // DeviceError naming the chip and line when the line does not exist or is busy.
  virtual std::unique_ptr<OutputLine> RequestOutput(unsigned offset, bool active_low, bool initial,
                                                    const std::string& consumer) = 0;
  virtual std::unique_ptr<InputLine> RequestRisingEdge(unsigned offset, const std::string& consumer) = 0;
};

// libgpiod: `chip` is a name ("gpiochip0"), a number ("0"), a path ("/dev/gpiochip0") or a label. DeviceError when
// no such chip exists (the message lists what to check).
std::unique_ptr<Chip> OpenChip(const std::string& chip);

// A line that resets the PL: Pulse() asserts it for `pulse`, then releases it and waits `settle`.
struct ResetLineOptions {
  std::string chip;          // e.g. "gpiochip0" (Zynq: the PS GPIO controller, EMIO lines from offset 54)
  unsigned line = 0;
  bool active_low = true;    // FCLK_RESET-style resets are active low
  std::chrono::microseconds pulse{100};
  std::chrono::microseconds settle{100};

  void Check() const;  // InputError naming the field
};

class ResetLine {
 public:
  ResetLine(std::unique_ptr<OutputLine> line, const ResetLineOptions& options);
  void Pulse();

 private:
  std::unique_ptr<OutputLine> line_;
  ResetLineOptions options_;
};

// Opens the chip and requests the line through libgpiod (deasserted).
std::unique_ptr<ResetLine> OpenResetLine(const ResetLineOptions& options);

// The fake for tests: records every level written, fires edges when told to.
class FakeChip : public Chip {
 public:
  struct Event {
    unsigned offset;
    bool value;
  };
  explicit FakeChip(unsigned lines = 64) : lines_(lines) {}
  std::string name() const override { return "fake"; }
  std::unique_ptr<OutputLine> RequestOutput(unsigned offset, bool active_low, bool initial,
                                            const std::string& consumer) override;
  std::unique_ptr<InputLine> RequestRisingEdge(unsigned offset, const std::string& consumer) override;

  // Physical levels written, in order.
  const std::vector<Event>& writes() const { return *writes_; }
  // Queues a rising edge on `offset` for the next WaitRisingEdge.
  void Raise(unsigned offset);

 private:
  unsigned lines_;
  std::shared_ptr<std::vector<Event>> writes_ = std::make_shared<std::vector<Event>>();
  std::shared_ptr<std::vector<unsigned>> pending_ = std::make_shared<std::vector<unsigned>>();
  std::vector<unsigned> requested_;
};

}  // namespace covis::drivers::gpio
