#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "sw/accel/accel_options.h"
#include "sw/core/accel_stats.h"

namespace covis {

// One scene descriptor and its nearest model descriptor.
struct DescriptorMatch {
  int scene_row = 0;
  int model_row = 0;
  float squared_distance = 0;  // squared L2 distance in float descriptor units (SHOT: unit-norm vectors)
};

// The correspondence search of correspondence grouping: the nearest model descriptor of every scene descriptor.
// Backends: "flann" (PCL's KdTreeFLANN, as PCL's tutorial), "exact" and "accel" (covis::Matcher's exact software
// engine and its accelerator backend: "accel" = "accel:sim", the Verilator twin; "accel:board"; "accel:auto").
class CorrespondenceSearch {
 public:
  virtual ~CorrespondenceSearch() = default;
  virtual std::string Name() const = 0;

  // `model` and `scene`: CV_32F, same column count, finite rows only. Returns one match per scene row, in row order
  // (a backend that cannot find a neighbour for a row leaves it out).
  virtual std::vector<DescriptorMatch> Nearest(const cv::Mat& model, const cv::Mat& scene) = 0;

  // Simulated fabric time [ms] of the last Nearest() at the accelerator's configured clock, when the backend is an
  // accelerator twin that counts cycles; nullopt for software backends.
  virtual std::optional<double> LastFabricMs() const { return std::nullopt; }
  // Clock [MHz] LastFabricMs() assumes; nullopt for software backends.
  virtual std::optional<double> FabricClockMhz() const { return std::nullopt; }
  // What the last Nearest() cost as the Matcher reports it (backend, cycles, phases); nullopt when not a Matcher.
  virtual std::optional<AccelRunStats> LastRun() const { return std::nullopt; }
};

// PCL's KdTreeFLANN (one randomised kd-tree, exact search as PCL configures it).
std::unique_ptr<CorrespondenceSearch> CreateFlannSearch();

// covis::Matcher, exact software engine (bf) on u8-quantised descriptors; throws InputError when this build has no
// covis_match.
std::unique_ptr<CorrespondenceSearch> CreateExactMatcherSearch();

// covis::Matcher on the matcher accelerator `accel` selects: sim (twin), board or auto (board when present, else
// exact software); one accelerator for every search of the returned object. A sim or board search that fell back
// to software throws DeviceError. InputError for accel off or a build without sw/match.
std::unique_ptr<CorrespondenceSearch> CreateAcceleratedMatcherSearch(const accel::AccelOptions& accel);

// Further backends that live outside covis_recognize register a factory under their name; register from a source
// compiled into the executable itself, so the linker keeps it. A factory throws DeviceError when its device is not
// reachable.
using CorrespondenceSearchFactory = std::function<std::unique_ptr<CorrespondenceSearch>()>;
struct CorrespondenceSearchRegistration {
  CorrespondenceSearchRegistration(const std::string& name, CorrespondenceSearchFactory factory);
};

// Backend by name ("flann", "exact", "accel", "accel:sim|board|auto", or a registered one); throws InputError
// listing the backends this build has for an unknown or unavailable one. The accel searches run on the backend
// their name says ("accel" = sim) with the other settings of `accel` (timeout, reset line, board paths, twin).
std::unique_ptr<CorrespondenceSearch> CreateCorrespondenceSearch(const std::string& backend,
                                                                 const accel::AccelOptions& accel = {});

// Names CreateCorrespondenceSearch accepts in this build.
std::vector<std::string> CorrespondenceSearchBackends();

}  // namespace covis
