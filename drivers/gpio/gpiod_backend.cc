// The libgpiod 1.6 backend (C API; the 2.x API is incompatible, scripts/setup pins Debian's 1.6).
#include <gpiod.h>

#include <cerrno>
#include <cstring>

#include "drivers/gpio/gpio.h"
#include "drivers/device/errors.h"

namespace covis::drivers::gpio {

namespace {

class GpiodOutput final : public OutputLine {
 public:
  GpiodOutput(gpiod_line* line, std::string what) : line_(line), what_(std::move(what)) {}
  ~GpiodOutput() override { gpiod_line_release(line_); }
  void Set(bool active) override {
    if (gpiod_line_set_value(line_, active ? 1 : 0) != 0) {
      throw DeviceError("cannot set GPIO " + what_ + ": " + std::strerror(errno));
    }
  }

 private:
  gpiod_line* line_;
  std::string what_;
};

class GpiodInput final : public InputLine {
 public:
  GpiodInput(gpiod_line* line, std::string what) : line_(line), what_(std::move(what)) {}
  ~GpiodInput() override { gpiod_line_release(line_); }
  bool WaitRisingEdge(std::chrono::microseconds timeout) override {
    timespec ts;
    ts.tv_sec = static_cast<time_t>(timeout.count() / 1000000);
    ts.tv_nsec = static_cast<long>((timeout.count() % 1000000) * 1000);
    const int r = gpiod_line_event_wait(line_, &ts);
    if (r < 0) throw DeviceError("waiting on GPIO " + what_ + " failed: " + std::strerror(errno));
    if (r == 0) return false;
    gpiod_line_event event;
    if (gpiod_line_event_read(line_, &event) != 0) {
      throw DeviceError("reading the event of GPIO " + what_ + " failed: " + std::strerror(errno));
    }
    return event.event_type == GPIOD_LINE_EVENT_RISING_EDGE;
  }

 private:
  gpiod_line* line_;
  std::string what_;
};

class GpiodChip final : public Chip {
 public:
  GpiodChip(gpiod_chip* chip, std::string name) : chip_(chip), name_(std::move(name)) {}
  ~GpiodChip() override { gpiod_chip_close(chip_); }
  std::string name() const override { return name_; }

  std::unique_ptr<OutputLine> RequestOutput(unsigned offset, bool active_low, bool initial,
                                            const std::string& consumer) override {
    gpiod_line* line = Line(offset);
    gpiod_line_request_config config{};
    config.consumer = consumer.c_str();
    config.request_type = GPIOD_LINE_REQUEST_DIRECTION_OUTPUT;
    config.flags = active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
    if (gpiod_line_request(line, &config, initial ? 1 : 0) != 0) {
      throw DeviceError("cannot request " + What(offset) + " as output for " + consumer + ": " + std::strerror(errno));
    }
    return std::make_unique<GpiodOutput>(line, What(offset));
  }

  std::unique_ptr<InputLine> RequestRisingEdge(unsigned offset, const std::string& consumer) override {
    gpiod_line* line = Line(offset);
    if (gpiod_line_request_rising_edge_events(line, consumer.c_str()) != 0) {
      throw DeviceError("cannot request rising-edge events on " + What(offset) + " for " + consumer + ": " +
                        std::strerror(errno));
    }
    return std::make_unique<GpiodInput>(line, What(offset));
  }

 private:
  std::string What(unsigned offset) const { return "line " + std::to_string(offset) + " of " + name_; }
  gpiod_line* Line(unsigned offset) {
    gpiod_line* line = gpiod_chip_get_line(chip_, offset);
    if (line == nullptr) {
      throw DeviceError("GPIO chip " + name_ + " has no line " + std::to_string(offset) + " (it has " +
                        std::to_string(gpiod_chip_num_lines(chip_)) + ")");
    }
    return line;
  }
  gpiod_chip* chip_;
  std::string name_;
};

}  // namespace

std::unique_ptr<Chip> OpenChip(const std::string& chip) {
  gpiod_chip* handle = gpiod_chip_open_lookup(chip.c_str());
  if (handle == nullptr) {
    const int saved = errno;
    throw DeviceError("no GPIO chip '" + chip + "' (" + std::strerror(saved) +
                      "): check `ls /dev/gpiochip*` / `gpiodetect`, and that the PS GPIO controller is in the device "
                      "tree");
  }
  return std::make_unique<GpiodChip>(handle, gpiod_chip_name(handle));
}

}  // namespace covis::drivers::gpio
