// `covis cosim orb`: golden == HLS C-sim == RTL twin (both ORB IPs through the ORB driver) on the real images of a
// data folder, with the twin's cycles per frame and per phase.
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "sw/cli/cosim_registry.h"
#include "sw/accel/accelerator.h"
#include "sw/cli/args.h"
#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/core/real_images.h"
#include "sw/cosim/orb_cosim.h"

namespace covis::cosim {
namespace {

constexpr const char* kUsage =
    "usage: covis cosim orb [--data DIR] [--image FILE] [--nfeatures N] [--nlevels L] [--kitti N] [--limit N]\n"
    "                       [--backpressure SEED] [--stall P] [--phases]\n"
    "Runs ORB three ways on every real image under DIR (oxford-graf/graf1-6, opencv-box/box*, N KITTI frames of\n"
    "kitti07-mini spread over the sequence, rgbd-pair/1-2): the golden model (sw/orb), the HLS C-simulation of\n"
    "orb_level_accel + orb_patch_accel under the driver's schedule (hls/orb), and the RTL of both IPs in the PL\n"
    "twin through the ORB driver (drivers/orb). Prints per image: size, keypoints, golden=HLS, golden=RTL, twin\n"
    "cycles, simulated fabric ms at the twin clock (150 MHz), DDR bytes read/written, the twin's own speed. Exit\n"
    "code 1 on any mismatch or when the twin could not run.\n"
    "  --data DIR           data folder (default: $COVIS_DATA_DIR or the configured ../shared/data)\n"
    "  --image FILE         check this image instead of the data set (repeatable as a comma-separated list)\n"
    "  --nfeatures N        features over all levels (default 1000)\n"
    "  --nlevels L          pyramid levels 1..8 (default 8)\n"
    "  --kitti N            KITTI frames (default 20)\n"
    "  --limit N            only the first N images\n"
    "  --backpressure SEED  seeded random DDR stalls on AR, R, AW, W and B (probability --stall, default 0.3)\n"
    "  --stall P            stall probability with --backpressure (0..0.9)\n"
    "  --phases             also print every level's stream / Harris / describe cycles\n";

std::string Mb(uint64_t bytes) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2) << static_cast<double>(bytes) / 1e6;
  return s.str();
}

int RunOrbCosim(const std::vector<std::string>& argv) {
  const cli::Args args(argv, {"--data", "--image", "--nfeatures", "--nlevels", "--kitti", "--limit", "--backpressure",
                              "--stall"},
                       {"--help", "--phases"});
  if (args.Flag("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "'\n" + kUsage);
  OrbOptions options;
  options.nfeatures = args.GetInt("--nfeatures", 1000, {1, 1000000});
  options.nlevels = args.GetInt("--nlevels", 8, {1, kOrbMaxLevels});
  options.Check();
  const int kitti = args.GetInt("--kitti", 20, {0, 160});
  const int limit = args.GetInt("--limit", 0, {0, 1000000});
  double stall = 0.0;
  uint64_t seed = 1;
  if (args.Has("--backpressure")) {
    const int s = args.GetInt("--backpressure", 1, cli::kSeedRange);
    seed = static_cast<uint64_t>(s);
    stall = 0.3;
    if (args.Has("--stall")) {
      stall = args.GetDouble("--stall", 0.3, {0.01, 0.9});
    }
  } else if (args.Has("--stall")) {
    throw InputError("--stall needs --backpressure SEED");
  }

  std::vector<NamedImage> images;
  if (args.Has("--image")) {
    std::stringstream list(args.Get("--image", ""));
    for (std::string path; std::getline(list, path, ',');) {
      if (!std::filesystem::exists(path)) throw InputError("--image " + path + ": no such file");
      images.push_back({std::filesystem::path(path).filename().string(), path});
    }
  } else {
    const std::filesystem::path dir = args.Get("--data", DataDir().string());
    if (!std::filesystem::is_directory(dir)) throw InputError("--data " + dir.string() + ": not a directory");
    images = RealImages(dir, kitti);
    if (images.empty()) throw InputError("--data " + dir.string() + ": none of the ORB test images is there");
  }
  if (limit > 0 && static_cast<size_t>(limit) < images.size()) images.resize(limit);

  const accel::AccelOptions accel = OrbCosimAccelOptions(stall, seed);
  options.accel = accel;
  OrbAccelEngine orb(options, accel::Accelerator::Create(accel));
  std::cout << "ORB cosimulation: nfeatures " << options.nfeatures << ", " << options.nlevels << " levels, FAST t "
            << options.fast_threshold << ", twin clock " << accel.sim.twin.clock_hz / 1e6 << " MHz, "
            << (stall > 0 ? "seeded random DDR stalls p=" + std::to_string(stall).substr(0, 4) + " on AR/R/AW/W/B (seed " +
                                std::to_string(seed) + ")"
                          : std::string("no stalls"))
            << "\n";
  std::cout << std::left << std::setw(16) << "image" << std::setw(11) << "size" << std::right << std::setw(7)
            << "kps" << std::setw(11) << "gold=HLS" << std::setw(11) << "gold=RTL" << std::setw(11) << "cycles"
            << std::setw(10) << "fabric ms" << std::setw(10) << "DDR rd MB" << std::setw(10) << "DDR wr MB"
            << std::setw(9) << "twin s" << std::setw(10) << "Mcyc/s" << "\n";
  int mismatches = 0;
  uint64_t total_cycles = 0;
  double total_wall = 0;
  for (const NamedImage& e : images) {
    const cv::Mat gray = LoadGray8(e.path);
    const OrbCheck c = CheckOrbOnImage(gray, &orb);
    const double ms = c.run.fabric_seconds() * 1e3;
    std::cout << std::left << std::setw(16) << e.name << std::setw(11)
              << (std::to_string(c.size.width) + "x" + std::to_string(c.size.height)) << std::right << std::setw(7)
              << c.golden_keypoints << std::setw(11) << (c.hls_equal ? "yes" : "NO") << std::setw(11)
              << (c.rtl_equal ? "yes" : "NO") << std::setw(11) << c.run.cycles << std::setw(10) << std::fixed
              << std::setprecision(3) << ms << std::setw(10) << Mb(c.ddr_bytes_read) << std::setw(10)
              << Mb(c.ddr_bytes_written) << std::setw(9) << std::setprecision(2) << c.run.wall_seconds << std::setw(10)
              << (c.run.wall_seconds > 0 ? static_cast<double>(c.run.cycles) / c.run.wall_seconds / 1e6 : 0.0)
              << "\n";
    if (!c.equal()) {
      ++mismatches;
      std::cout << "    MISMATCH: " << c.mismatch << "\n";
    }
    if (args.Flag("--phases")) {
      for (size_t k = 0; k < c.run.levels.size(); ++k) {
        const OrbLevelRun& l = c.run.levels[k];
        std::cout << "    level " << k << " " << l.size.width << "x" << l.size.height << ": stream " << l.stream_cycles
                  << ", harris " << l.harris_cycles << " (" << l.candidates << " candidates), describe "
                  << l.describe_cycles << " (" << l.keypoints << " keypoints), " << l.corners << " corners\n";
      }
      std::cout << "    ARM steps (host CPU time, not in the cycles): " << std::setprecision(2)
                << c.run.arm_seconds * 1e3 << " ms\n";
    }
    total_cycles += c.run.cycles;
    total_wall += c.run.wall_seconds;
    std::cout.unsetf(std::ios::floatfield);
  }
  std::cout << images.size() << " image(s), " << mismatches << " mismatch(es); twin " << total_cycles << " cycles = "
            << std::fixed << std::setprecision(3) << static_cast<double>(total_cycles) / accel.sim.twin.clock_hz * 1e3
            << " ms simulated fabric time at " << accel.sim.twin.clock_hz / 1e6 << " MHz in " << std::setprecision(1)
            << total_wall << " s of simulation ("
            << (total_wall > 0 ? static_cast<double>(total_cycles) / total_wall / 1e6 : 0.0) << " M cycles/s)\n";
  return mismatches == 0 ? 0 : 1;
}

}  // namespace
}  // namespace covis::cosim

COVIS_COSIM_KERNEL("orb", "ORB (both IPs): golden == HLS == RTL twin through the driver on the real images",
                   covis::cosim::RunOrbCosim);
