#include "sw/cli/accel_option.h"

#include <memory>

#include "sw/accel/reset_line.h"
#include "sw/core/error.h"

namespace covis::cli {
namespace {

// --backend values and the --accel value each one means.
std::string AccelOfBackendAlias(const std::string& value) {
  if (value == "auto" || value == "board" || value == "sim" || value == "off") return value;
  if (value == "sw" || value == "bf" || value == "flann") return "off";
  throw InputError("option --backend must be one of auto|board|sim|off|sw|bf|flann, got '" + value +
                   "' (--backend is an alias of --accel; kernel-level hls/rtl runs are `covis cosim <kernel>`)");
}

std::string AccelValue(const Args& args) {
  const std::string accel = args.GetChoice("--accel", {"auto", "board", "sim", "off"}, "auto");
  if (!args.Has("--backend")) return accel;
  const std::string alias = AccelOfBackendAlias(args.Get("--backend", ""));
  if (args.Has("--accel") && alias != accel) {
    throw InputError("options --accel " + accel + " and --backend " + args.Get("--backend", "") +
                     " disagree (--backend is an alias of --accel; give one of them)");
  }
  return alias;
}

}  // namespace

std::set<std::string> WithAccelOptions(std::set<std::string> options) {
  options.insert({"--accel", "--backend", "--accel-timeout-ms", "--reset-gpio", "--uio-root", "--uio-map"});
  return options;
}

std::set<std::string> WithSearchOption(std::set<std::string> options) {
  options.insert("--search");
  return options;
}

accel::AccelOptions AccelFrom(const Args& args) {
  accel::AccelOptions o;
  o.backend = accel::ParseBackend(AccelValue(args));
  const int timeout_ms = args.GetInt("--accel-timeout-ms", 200, {1, 600000});
  o.timeout = std::chrono::milliseconds(timeout_ms);
  if (args.Has("--uio-root")) {
    const std::string root = args.Get("--uio-root", "/");
    if (root.empty()) throw InputError("option --uio-root needs a directory, got ''");
    o.board.sysfs_root = root + "/sys";
    o.board.dev_root = root + "/dev";
  }
  o.board.use_devmem = args.GetChoice("--uio-map", {"uio", "devmem"}, "uio") == "devmem";
  if (args.Has("--reset-gpio")) o.reset_line = accel::GpioResetLine(args.Get("--reset-gpio", ""));
  o.Check();
  return o;
}

std::string SoftwareSearchFrom(const Args& args) {
  const std::string search = args.GetChoice("--search", {"bf", "flann"}, "bf");
  const std::string backend = args.Get("--backend", "");
  if (backend == "bf" || backend == "flann") {
    if (args.Has("--search") && backend != search) {
      throw InputError("options --search " + search + " and --backend " + backend + " disagree (give one of them)");
    }
    return backend;
  }
  return search;
}

std::string KernelBackendName(const accel::AccelOptions& options, const std::string& software_name) {
  if (options.backend == accel::Backend::kOff) return software_name;
  return accel::BackendName(options.backend);
}

const char* AccelUsage() {
  return "  --accel auto|board|sim|off  where accelerated kernels run: auto (default) = the board when its\n"
         "                              accelerator is present, else software; board = the Zynq PL (error when\n"
         "                              absent); sim = the Verilator twin of the PL (prints simulated fabric time);\n"
         "                              off = software. Results are identical; one log line says which ran.\n"
         "  --backend B                 alias of --accel: auto|board|sim, or off|sw|bf|flann = --accel off\n"
         "  --accel-timeout-ms N        per accelerator call (board: wall time; sim: fabric time), default 200\n"
         "  --reset-gpio CHIP:LINE      GPIO line wired to the PL reset, pulsed after an accelerator fault\n"
         "  --uio-root DIR              look for DIR/sys/class/uio and DIR/dev instead of / (tests, chroots)\n"
         "  --uio-map uio|devmem        registers through the UIO mapping (default) or /dev/mem at the sysfs address\n"
         "                              (fallback for kernels without UIO mmap; needs root)\n";
}

const char* SearchUsage() {
  return "  --search bf|flann           the software search (what runs when the accelerator does not): bf = exact\n"
         "                              brute force (default), flann = approximate FLANN; --backend bf|flann too\n";
}

}  // namespace covis::cli
