#pragma once
// `covis demo`: the project's own synthetic RGB-D sequence (sw/synth) through the monocular SfM pipeline
// (sw/sfm) with the kernels on the accelerators' Verilator twin (or a board), every hardware result compared with
// the golden software before the pipeline uses it, and a report folder.

#include <filesystem>
#include <string>

#include "sw/accel/accel_options.h"
#include "sw/pipeline/cosim_check.h"
#include "sw/pipeline/cosim_orb.h"
#include "sw/sfm/run.h"

namespace covis::pipeline {

struct DemoOptions {
  std::filesystem::path out = "covis-demo";
  bool force = false;  // reuse / overwrite a non-empty `out`
  int frames = 30;
  uint64_t seed = 3;
  int width = 640, height = 480;
  // sim (default) or board: the hardware to check; off: the software pipeline only, nothing to cosimulate.
  accel::AccelOptions accel = [] {
    accel::AccelOptions a;
    a.backend = accel::Backend::kSim;
    return a;
  }();
  DetectorHardware detector = DetectorHardware::kAuto;  // ORB accelerator, or FAST IP per level (cosim_orb.h)
  bool progress = true;  // progress lines on stderr
  void Check() const;    // InputError naming the bad value
};

struct DemoReport {
  sfm::RunReport sfm;
  bool cosimulated = false;       // false with --accel off
  std::string detector_hardware;  // which kernels of the detector ran on the hardware
  std::string matcher_hardware;
  CosimTotals orb, matcher;       // every checked call of the run (the SfM run and the match picture)
  double synth_seconds = 0, sfm_seconds = 0, total_seconds = 0;  // wall time of this process
  std::filesystem::path out;
};

// Writes into options.out: sequence/ (the rendered frames, ground truth, calibration), the SfM outputs
// (trajectory.tum / .kitti, map.ply, stages.csv / .json / .png, trajectory.png, frames.csv, report.txt),
// matches.png (frame 0 against a later frame, hardware matcher, ratio test) and demo.md (the summary below).
// Throws CosimMismatch when a hardware result differs from the golden software, InputError for bad options or a
// non-empty `out` without `force`, DeviceError when the hardware cannot be reached.
DemoReport RunDemo(const DemoOptions& options);

// The summary: what ran where, the cosimulation counts, ATE / tracking, the per-stage table, the files.
std::string FormatDemoSummary(const DemoReport& report);

}  // namespace covis::pipeline
