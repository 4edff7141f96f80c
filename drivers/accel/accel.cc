#include "drivers/accel/accel.h"

#include <mutex>

#include "drivers/device/errors.h"

namespace covis::drivers {
namespace {

std::mutex& DefaultMutex() {
  static std::mutex mutex;
  return mutex;
}

AccelOptions& DefaultSlot() {
  static AccelOptions options;
  return options;
}

}  // namespace

AccelBackend ParseAccelBackend(const std::string& text) {
  if (text == "auto") return AccelBackend::kAuto;
  if (text == "board") return AccelBackend::kBoard;
  if (text == "sim") return AccelBackend::kSim;
  if (text == "off") return AccelBackend::kOff;
  throw InputError("accelerator backend '" + text + "' is not one of auto, board, sim, off");
}

const char* AccelBackendName(AccelBackend backend) {
  switch (backend) {
    case AccelBackend::kAuto: return "auto";
    case AccelBackend::kBoard: return "board";
    case AccelBackend::kSim: return "sim";
    case AccelBackend::kOff: return "off";
  }
  return "?";
}

void AccelOptions::Check() const {
  if (timeout.count() <= 0) throw InputError("accelerator timeout must be positive");
  if (backend == AccelBackend::kBoard || backend == AccelBackend::kAuto) board.Check();
  if (backend == AccelBackend::kSim) sim.Check();
}

std::unique_ptr<Platform> OpenAccelPlatform(const AccelOptions& options, const std::string& device_name,
                                            std::string* why) {
  options.Check();
  switch (options.backend) {
    case AccelBackend::kOff:
      *why = "--accel off";
      return nullptr;
    case AccelBackend::kSim:
      *why = "twin of the PL";
      return std::make_unique<SimPlatform>(options.sim);
    case AccelBackend::kBoard:
      if (!UioDevicePresent(options.board, device_name)) {
        throw DeviceError("--accel board: no UIO device named '" + device_name + "' under " + options.board.sysfs_root +
                          "/class/uio");
      }
      *why = "board";
      return std::make_unique<UioPlatform>(options.board);
    case AccelBackend::kAuto:
      if (UioDevicePresent(options.board, device_name)) {
        *why = "board (found " + device_name + ")";
        return std::make_unique<UioPlatform>(options.board);
      }
      *why = "no UIO device '" + device_name + "' under " + options.board.sysfs_root + "/class/uio";
      return nullptr;
  }
  return nullptr;
}

void SetDefaultAccelOptions(const AccelOptions& options) {
  options.Check();
  std::lock_guard<std::mutex> lock(DefaultMutex());
  DefaultSlot() = options;
}

AccelOptions DefaultAccelOptions() {
  std::lock_guard<std::mutex> lock(DefaultMutex());
  return DefaultSlot();
}

std::string ResetAfterFault(const AccelOptions& options, Platform* platform, const std::function<void()>& soft_reset,
                            const std::string& soft_reset_name) {
  if (options.reset_line && options.reset_line()) return "PL reset through the reset line";
  if (platform && platform->ResetFabric()) return "PL reset (" + platform->name() + ")";
  if (!soft_reset) return "no reset";
  try {
    soft_reset();
    return soft_reset_name;
  } catch (const DeviceError& e) {
    return soft_reset_name + " failed too: " + e.what();
  }
}

}  // namespace covis::drivers
