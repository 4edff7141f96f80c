#pragma once
// GPIO lines next to the accelerators: the PL reset line (a PS EMIO output wired to the IPs' reset), a done /
// interrupt line (input, rising edge), a status LED or camera trigger (output). Behind an interface so that the
// drivers are tested with a fake; the real backend is libgpiod 1.6 (gpiod_backend.cc).

#include <chrono>
#include <functional>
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

// A line is valid only while its chip is open: libgpiod 1.6's gpiod_chip_close releases and frees every line of the
// chip, so whoever keeps a line keeps its chip as well (ResetLine does).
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
  std::string chip;          // e.g. "zynq_gpio" or "gpiochip0" (Zynq: the PS GPIO controller, EMIO lines from 54)
  unsigned line = 0;
  // hw/top/deploy/covis_bd.tcl wires EMIO GPIO 0 to the PL reset active high: the EMIO output reads 0 from PS reset
  // until Linux requests the line, so an active-low reset would hold the PL in reset until then.
  bool active_low = false;
  std::chrono::microseconds pulse{100};
  std::chrono::microseconds settle{100};

  void Check() const;  // InputError naming the field
};

class ResetLine {
 public:
  // Requests options.line of `chip` (deasserted) and keeps the chip open for as long as it holds the line.
  ResetLine(std::unique_ptr<Chip> chip, const ResetLineOptions& options);
  void Pulse();

 private:
  std::unique_ptr<Chip> chip_;       // declared before the line: released after it
  std::unique_ptr<OutputLine> line_;
  ResetLineOptions options_;
};

using ChipOpener = std::function<std::unique_ptr<Chip>(const std::string& chip)>;

// Opens the chip (libgpiod unless told otherwise) and requests the line (deasserted).
std::unique_ptr<ResetLine> OpenResetLine(const ResetLineOptions& options, const ChipOpener& open_chip = OpenChip);

// The fake for tests: records every level written, fires edges when told to. Its lines die with it, as libgpiod
// 1.6's do (gpiod_chip_close releases and frees every line of the chip): a line used or released after its chip
// is gone throws std::logic_error or is counted, where libgpiod would touch freed memory.
class FakeChip : public Chip {
 public:
  struct Event {
    unsigned offset;
    bool value;
  };
  // What the chip's lines did; the test may keep it beyond the chip's life.
  struct Log {
    std::vector<Event> writes;     // physical levels, in order
    std::vector<unsigned> pending; // rising edges not yet waited for
    unsigned uses_after_close = 0; // lines set, waited on or released after the chip was closed
  };
  explicit FakeChip(unsigned lines = 64, std::shared_ptr<Log> log = std::make_shared<Log>())
      : lines_(lines), log_(std::move(log)) {}
  ~FakeChip() override;
  FakeChip(const FakeChip&) = delete;
  FakeChip& operator=(const FakeChip&) = delete;
  std::string name() const override { return "fake"; }
  std::unique_ptr<OutputLine> RequestOutput(unsigned offset, bool active_low, bool initial,
                                            const std::string& consumer) override;
  std::unique_ptr<InputLine> RequestRisingEdge(unsigned offset, const std::string& consumer) override;

  const std::vector<Event>& writes() const { return log_->writes; }
  const std::shared_ptr<Log>& log() const { return log_; }
  // Queues a rising edge on `offset` for the next WaitRisingEdge.
  void Raise(unsigned offset);

 private:
  unsigned lines_;
  std::shared_ptr<Log> log_;
  std::shared_ptr<bool> open_ = std::make_shared<bool>(true);
  std::vector<unsigned> requested_;
};

}  // namespace covis::drivers::gpio
