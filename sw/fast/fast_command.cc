// covis fast: FAST-9/16 corners of one image through the software golden model, the HLS kernel (C-simulation)
// or the RTL (Verilator twin), with CSV and overlay output.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "hls/fast/fast_csim.h"
#include "sw/cli/args.h"
#include "sw/cli/command.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/fast/fast9.h"
#include "sw/fast/fast_output.h"
#if COVIS_HAVE_FAST_TWIN
#include "sim/fast/fast_twin.h"
#endif

namespace covis {
namespace {

constexpr char kUsage[] =
    "usage: covis fast --image FILE [--threshold T] [--backend sw|hls|rtl] [--out OVERLAY.png] [--csv CORNERS.csv]\n"
    "                  [--force]\n"
    "\n"
    "FAST-9/16 corners with 3x3 non-maximum suppression, identical to cv::FAST(image, kps, T, true).\n"
    "\n"
    "  --image FILE     8-bit image (colour is converted to grey with BGR2GRAY; 16-bit images are refused)\n"
    "  --threshold T    0..255, default 20\n"
    "  --backend B      sw  = golden software model (SIMD, the ARM fallback), default\n"
    "                   hls = the HLS kernel hls/fast/fast_accel.cc run as C-simulation\n"
    "                   rtl = the SystemVerilog fast_accel in its Verilator twin (prints simulated cycles)\n"
    "                   hls and rtl take images up to the accelerator's maximum width\n"
    "  --out FILE       overlay image (.png/.jpg) with a circle around each corner\n"
    "  --csv FILE       corners as CSV: header x,y,score, one corner per line, raster order\n"
    "  --force          overwrite existing output files (otherwise an existing file is an error)\n";

struct BackendResult {
  std::vector<FastCorner> corners;
  std::string detail;  // backend-specific facts for the summary line
};

void CheckAcceleratorResult(const char* backend, uint32_t status, bool terminated, const std::string& stream_error,
                            uint32_t corner_count, size_t decoded) {
  if (status != 0) {
    char hex[16];
    std::snprintf(hex, sizeof(hex), "0x%X", status);
    throw DeviceError(std::string(backend) + ": accelerator reported STATUS " + hex);
  }
  if (!terminated) throw DeviceError(std::string(backend) + ": corner stream malformed: " + stream_error);
  if (corner_count != decoded) {
    throw DeviceError(std::string(backend) + ": CORNER_COUNT " + std::to_string(corner_count) + " but " +
                      std::to_string(decoded) + " records received");
  }
}

BackendResult RunBackend(const std::string& backend, const cv::Mat& gray, int threshold) {
  BackendResult result;
  if (backend == "sw") {
    result.corners = DetectFast9(gray, {threshold});
    return result;
  }
  if (gray.cols > static_cast<int>(kFastMaxWidth) || gray.rows > static_cast<int>(kFastMaxHeight)) {
    throw InputError("image is " + std::to_string(gray.cols) + "x" + std::to_string(gray.rows) +
                     ", larger than the FAST accelerator's maximum of " + std::to_string(kFastMaxWidth) + "x" +
                     std::to_string(kFastMaxHeight) + " (backend " + backend + "); use --backend sw");
  }
  if (backend == "hls") {
    FastAccelResult r = RunFastAccelCsim(gray, static_cast<uint32_t>(threshold));
    CheckAcceleratorResult("hls", r.status, r.terminated, r.stream_error, r.corner_count, r.corners.size());
    result.corners = std::move(r.corners);
    return result;
  }
#if COVIS_HAVE_FAST_TWIN
  sim::TwinResult r = sim::RunFastTwin(gray, static_cast<uint32_t>(threshold));
  CheckAcceleratorResult("rtl", r.status, r.terminated, r.stream_error, r.corner_count, r.corners.size());
  char detail[160];
  std::snprintf(detail, sizeof(detail), ", %llu simulated cycles (%.3f cycles/pixel; %.3f ms at 150 MHz)",
                static_cast<unsigned long long>(r.cycles), static_cast<double>(r.cycles) / gray.total(),
                static_cast<double>(r.cycles) / 150e3);
  result.detail = detail;
  result.corners = std::move(r.corners);
  return result;
#else
  throw InputError("backend rtl is not built: this build has no FAST Verilator twin (sim/fast)");
#endif
}

int RunFastCommand(const std::vector<std::string>& argv) {
  if (std::find_if(argv.begin(), argv.end(), [](const std::string& a) { return a == "--help" || a == "-h"; }) !=
      argv.end()) {
    std::cout << kUsage;
    return 0;
  }
  const cli::Args args(argv, {"--image", "--threshold", "--backend", "--out", "--csv"}, {"--force"});
  if (!args.Positional().empty()) throw InputError("unexpected argument '" + args.Positional()[0] + "' (see --help)");
  const std::string image_path = args.Require("--image");
  FastOptions options;
  options.threshold = args.GetInt("--threshold", 20);
  options.Check();
  const std::string backend = args.GetChoice("--backend", {"sw", "hls", "rtl"}, "sw");
  const std::string out_path = args.Get("--out", "");
  const std::string csv_path = args.Get("--csv", "");
  const bool force = args.Flag("--force");
  // Refuse bad output paths before any work is done.
  if (!out_path.empty()) CheckOutputPath(out_path, force);
  if (!csv_path.empty()) CheckOutputPath(csv_path, force);
  if (!out_path.empty() && out_path == csv_path) throw InputError("--out and --csv name the same file: " + out_path);

  const cv::Mat gray = LoadGray8(image_path);
  const BackendResult result = RunBackend(backend, gray, options.threshold);

  std::cout << image_path << ": " << gray.cols << "x" << gray.rows << ", threshold " << options.threshold
            << ", backend " << backend << ": " << result.corners.size() << " corners" << result.detail << "\n";
  if (!csv_path.empty()) {
    WriteCornersCsv(result.corners, csv_path);
    std::cout << "corners written to " << csv_path << "\n";
  }
  if (!out_path.empty()) {
    WriteImage(DrawCornerOverlay(gray, result.corners), out_path);
    std::cout << "overlay written to " << out_path << "\n";
  }
  return 0;
}

}  // namespace
}  // namespace covis

COVIS_CLI_COMMAND("fast", "FAST-9 corners of an image (sw golden model, hls C-sim, or rtl twin)",
                  covis::RunFastCommand);
