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
  options.insert({"--accel", "--backend", "--accel-timeout-ms", "--reset-gpio", "--uio-root", "--uio-map",
                  "--on-fault", "--max-faults", "--twin-faults", "--twin-fault-seed"});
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
  if (args.Has("--on-fault")) {
    o.on_fault = args.GetChoice("--on-fault", {"fallback", "fail"}, "fallback") == "fallback" ? accel::OnFault::kFallBack
                                                                                           : accel::OnFault::kFail;
  }
  o.max_faults = args.GetInt("--max-faults", o.max_faults, {1, 1000000});
  if (args.Has("--twin-faults") || args.Has("--twin-fault-seed")) {
    if (o.backend != accel::Backend::kSim) {
      throw InputError("options --twin-faults / --twin-fault-seed inject faults into the twin; they need --accel sim");
    }
    // One probability per accepted DDR burst, shared equally by SLVERR, DECERR and a hang until the PL reset.
    const double p = args.GetDouble("--twin-faults", 0.0, {0.0, 0.5});
    o.sim.twin.ddr.fault_slverr = o.sim.twin.ddr.fault_decerr = o.sim.twin.ddr.fault_hang = p / 3.0;
    o.sim.twin.ddr.fault_seed = static_cast<uint64_t>(args.GetInt("--twin-fault-seed", 1, cli::kSeedRange));
  }
  if (args.Has("--max-faults") && !o.FallsBack()) {
    throw InputError("option --max-faults counts faults survived by falling back; --accel " +
                     std::string(accel::BackendName(o.backend)) + " does not fall back (add --on-fault fallback)");
  }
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
         "                              accelerator is present, else software, and software after a fault; board =\n"
         "                              the Zynq PL (an error when it is absent or faults); sim = the Verilator twin\n"
         "                              of the PL (prints simulated fabric time; a fault is an error); off =\n"
         "                              software. Results are identical; one log line says which ran.\n"
         "  --on-fault fallback|fail    what a device fault does: fallback = warn, reset the PL, answer in software\n"
         "                              (default under auto), fail = an error (default under board and sim)\n"
         "  --max-faults N              with fallback: faults per kernel survived, each followed by the PL reset\n"
         "                              and a retry on the fabric, before it runs in software for good (default 1)\n"
         "  --twin-faults P              sim: each DDR burst of the twin fails with probability P (0..0.5), as\n"
         "                              SLVERR, DECERR or a hang until the PL reset, a third each (fault injection)\n"
         "  --twin-fault-seed S          seed of those faults (default 1)\n"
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
