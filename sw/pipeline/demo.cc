#include "sw/pipeline/demo.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <set>
#include <iostream>
#include <sstream>

#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sw/accel/accelerator.h"
#include "sw/core/atomic_file.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/core/output_folder.h"
#include "sw/cosim/cosim_matcher.h"
#include "sw/fast/fast_accel_engine.h"
#include "sw/match/match_accel_engine.h"
#include "sw/orb/orb_accel_engine.h"
#include "sw/pipeline/cosim_orb.h"
#include "sw/sfm/front_end.h"
#include "sw/synth/synth_sequence.h"

namespace covis::pipeline {
namespace fs = std::filesystem;

void DemoOptions::Check() const {
  if (out.empty()) throw InputError("demo: --out must not be empty");
  if (frames < 10 || frames > 2000) throw InputError("demo: --frames " + std::to_string(frames) + ": expected 10..2000");
  if (width < 160 || height < 120 || width > 2048 || height > 2048) {
    throw InputError("demo: --size " + std::to_string(width) + "x" + std::to_string(height) +
                     ": expected 160x120 .. 2048x2048 (the FAST IP's MAX_WIDTH is 2048)");
  }
  if (accel.backend == accel::Backend::kAuto) {
    throw InputError("demo: --accel auto would check nothing when no board is present; say sim, board or off");
  }
  accel.Check();
}

namespace {

double Since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

OrbOptions OrbFrom(const sfm::FrontEndOptions& fo) {
  OrbOptions o;
  o.nfeatures = fo.num_features;
  o.scale_factor = fo.scale_factor;
  o.nlevels = fo.levels;
  o.fast_threshold = fo.fast_threshold;
  return o;
}

match::MatcherOptions MatcherFrom(const accel::AccelOptions& accel) {
  match::MatcherOptions o;
  o.accel = accel;
  o.accel.backend = accel.backend == accel::Backend::kBoard ? accel::Backend::kBoard : accel::Backend::kSim;
  o.norm = cv::NORM_HAMMING;
  return o;
}

void Accumulate(CosimTotals* sum, const CosimTotals& part) {
  sum->calls += part.calls;
  sum->items += part.items;
  sum->fabric_cycles += part.fabric_cycles;
  if (part.clock_hz > 0) sum->clock_hz = part.clock_hz;
}

// Every name a run writes in its folder (what --force may replace in a folder without manifest).
const std::set<std::string> kOutputNames = {"demo.md",        "sequence",   "matches.png", "trajectory.tum", "trajectory.kitti",
                                            "map.ply",        "stages.csv", "stages.json", "stages.png",     "trajectory.png",
                                            "frames.csv",     "report.txt"};

// Frame 0 against a later frame through the same checked hardware, ratio test, drawn side by side into `folder`.
void DrawMatchPicture(const fs::path& sequence, const fs::path& folder, int frames, const DemoOptions& options, const sfm::FrontEndOptions& fo,
                      const std::shared_ptr<accel::Accelerator>& accelerator,
                      const std::shared_ptr<accel::Accelerator>& matcher_accelerator, DemoReport* report) {
  const int later = std::max(1, std::min(frames - 1, frames / 10));  // about the baseline a keyframe spans
  char a[32], b[32];
  std::snprintf(a, sizeof(a), "gray/%06d.png", 0);
  std::snprintf(b, sizeof(b), "gray/%06d.png", later);
  const cv::Mat first = cv::imread((sequence / a).string(), cv::IMREAD_GRAYSCALE);
  const cv::Mat second = cv::imread((sequence / b).string(), cv::IMREAD_GRAYSCALE);
  if (first.empty() || second.empty()) throw InputError("demo: cannot read " + (sequence / a).string() + " / " + b);
  std::vector<cv::KeyPoint> k1, k2;
  cv::Mat d1, d2;
  std::vector<std::vector<cv::DMatch>> knn;
  CosimTotals orb_totals, match_totals;
  if (report->cosimulated) {
    CosimOrb orb(OrbFrom(fo), accelerator, options.detector);
    orb.detectAndCompute(first, cv::noArray(), k1, d1);
    orb.detectAndCompute(second, cv::noArray(), k2, d2);
    CosimMatcher matcher(MatcherFrom(options.accel), matcher_accelerator);
    matcher.add(std::vector<cv::Mat>{d1});
    matcher.knnMatch(d2, knn, 2);
    orb_totals = orb.totals();
    match_totals = matcher.totals();
  } else {
    sfm::FrontEnd fe = sfm::CreateFrontEnd(fo);
    fe.detector->detectAndCompute(first, cv::noArray(), k1, d1);
    fe.detector->detectAndCompute(second, cv::noArray(), k2, d2);
    fe.matcher->clear();
    fe.matcher->add(std::vector<cv::Mat>{d1});
    fe.matcher->train();
    fe.matcher->knnMatch(d2, knn, 2);
  }
  Accumulate(&report->orb, orb_totals);
  Accumulate(&report->matcher, match_totals);
  std::vector<cv::DMatch> good;
  for (const auto& row : knn) {
    if (row.size() == 2 && row[0].distance < fo.ratio * row[1].distance) {
      cv::DMatch m = row[0];
      std::swap(m.queryIdx, m.trainIdx);  // drawMatches: query indexes the first image
      good.push_back(m);
    }
  }
  std::sort(good.begin(), good.end(), [](const cv::DMatch& x, const cv::DMatch& y) { return x.distance < y.distance; });
  const size_t total = good.size();
  if (good.size() > 300) good.resize(300);
  cv::Mat picture;
  cv::drawMatches(first, k1, second, k2, good, picture, cv::Scalar(0, 255, 0), cv::Scalar(0, 0, 255), {},
                  cv::DrawMatchesFlags::DEFAULT);
  char caption[200];
  std::snprintf(caption, sizeof(caption), "frame 0 vs frame %d: %zu ratio-test matches (best %zu drawn), %zu / %zu keypoints",
                later, total, good.size(), k1.size(), k2.size());
  cv::putText(picture, caption, {10, 24}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 255, 255), 2);
  WriteImageFile(folder / "matches.png", picture);
}

// The board's devices the demo checks, before anything is written: the matcher and a detector IP (the ORB
// accelerator, or the FAST IP when the detector allows it). DeviceError naming the missing device.
void RequireBoardKernels(accel::Accelerator& accelerator, DetectorHardware detector) {
  std::string why;
  accelerator.PlatformFor(match::MatcherSite(), &why);
  if (detector == DetectorHardware::kFastIp) {
    accelerator.PlatformFor(FastKernelSite(), &why);
    return;
  }
  try {
    accelerator.PlatformFor(OrbKernelSite(), &why);
  } catch (const DeviceError&) {
    if (detector == DetectorHardware::kOrbIp) throw;
    accelerator.PlatformFor(FastKernelSite(), &why);
  }
}

std::string Ms(double seconds) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.3f", seconds * 1e3);
  return buf;
}

}  // namespace

DemoReport RunDemo(const DemoOptions& options) {
  options.Check();
  const auto t0 = std::chrono::steady_clock::now();
  DemoReport report;
  report.out = options.out;
  report.cosimulated = options.accel.backend != accel::Backend::kOff;
  // One accelerator for every checked kernel of the run (one board DMA memory, one twin per PL top).
  const std::shared_ptr<accel::Accelerator> accelerator =
      report.cosimulated ? accel::Accelerator::Create(options.accel) : nullptr;
  if (options.accel.backend == accel::Backend::kBoard) RequireBoardKernels(*accelerator, options.detector);
  // `out` is checked before any work and replaced only once the run is complete.
  ReportFolder folder(options.out, options.force, kOutputNames, "demo");
  const fs::path& staging = folder.Stage();

  // 1. The sequence.
  const fs::path sequence = staging / "sequence";
  synth::SynthOptions so;
  so.frames = options.frames;
  so.seed = options.seed;
  so.intrinsics.width = options.width;
  so.intrinsics.height = options.height;
  so.intrinsics.cx = (options.width - 1) / 2.0;
  so.intrinsics.cy = (options.height - 1) / 2.0;
  so.intrinsics.fx = so.intrinsics.fy = 525.0 * options.width / 640.0;
  if (options.progress) {
    std::cerr << "[1/3] rendering " << options.frames << " frames " << options.width << "x" << options.height
              << " (seed " << options.seed << ") into " << (options.out / "sequence").string() << "\n";
  }
  synth::WriteSynthFiles(sequence, so);
  report.synth_seconds = Since(t0);

  // 2. SfM with the checked hardware front end.
  sfm::RunOptions run;
  run.data = sequence.string();
  run.data_shown_as = options.out / "sequence";
  run.out = staging;
  run.out_is_staged = true;
  run.progress = options.progress;
  // Every front end the pipeline asks for (it may build more than one), kept to read their totals afterwards.
  std::vector<cv::Ptr<CosimOrb>> orbs;
  std::vector<cv::Ptr<CosimMatcher>> matchers;
  // One matcher accelerator (one twin) for every checked matcher of the run.
  const std::shared_ptr<accel::Accelerator> matcher_accelerator =
      report.cosimulated ? accel::Accelerator::Create(MatcherFrom(options.accel).accel) : nullptr;
  if (report.cosimulated) {
    // The accelerated path; RunSfm also runs the software path beside it (its column of the per-stage table and a
    // pose-by-pose comparison of the two).
    run.vo.front_end.backend =
        options.accel.backend == accel::Backend::kBoard ? sfm::FrontEndBackend::kBoard : sfm::FrontEndBackend::kSim;
    const accel::AccelOptions accel = options.accel;
    const DetectorHardware detector = options.detector;
    run.vo.front_end_factory = [&orbs, &matchers, accel, accelerator, detector,
                                matcher_accelerator](const sfm::FrontEndOptions& fo) {
      sfm::FrontEnd fe;
      auto orb = orbs.emplace_back(cv::makePtr<CosimOrb>(OrbFrom(fo), accelerator, detector));
      auto matcher = matchers.emplace_back(cv::makePtr<CosimMatcher>(MatcherFrom(accel), matcher_accelerator));
      fe.accelerator = accelerator;
      fe.detector = orb;
      fe.matcher = matcher;
      fe.detector_name = "covis::Orb, cosim [" + orb->hardware() + "]";
      fe.matcher_name = "covis::Matcher, cosim [" + matcher->hardware() + " vs exact bf]";
      CosimOrb* o = orb.get();
      CosimMatcher* m = matcher.get();
      fe.detector_run = [o] { return o->last_run(); };
      fe.matcher_run = [m] { return m->last_run(); };
      return fe;
    };
  }
  if (options.progress) {
    std::cerr << "[2/3] SfM on the sequence"
              << (report.cosimulated ? ", hardware results checked against the golden software on every frame" : "")
              << "\n";
  }
  const auto t1 = std::chrono::steady_clock::now();
  report.sfm = sfm::RunSfm(run);
  report.sfm_seconds = Since(t1);
  for (const auto& orb : orbs) {
    report.detector_hardware = orb->hardware();
    Accumulate(&report.orb, orb->totals());
  }
  for (const auto& matcher : matchers) {
    report.matcher_hardware = matcher->hardware();
    Accumulate(&report.matcher, matcher->totals());
  }

  // 3. The match picture and the summary.
  if (options.progress) std::cerr << "[3/3] match picture and summary\n";
  DrawMatchPicture(sequence, staging, options.frames, options, run.vo.front_end, accelerator, matcher_accelerator, &report);
  report.total_seconds = Since(t0);
  WriteTextFileAtomically(staging / "demo.md", FormatDemoSummary(report));
  folder.Commit();
  return report;
}

std::string FormatDemoSummary(const DemoReport& r) {
  std::ostringstream o;
  o << "# covis demo\n\n";
  if (r.cosimulated) {
    const double clock = std::max(r.orb.clock_hz, r.matcher.clock_hz);
    o << "Hardware (checked against the golden software on every call; a difference stops the run):\n"
      << "- detector: " << r.detector_hardware << "\n"
      << "- matcher: " << r.matcher_hardware << "\n"
      << "- everything else (selection, geometry, PnP, bundle adjustment) on the host CPU, as on the ARM\n\n"
      << "Cosimulation: ORB " << r.orb.calls << " calls, " << r.orb.items << " corners/keypoints equal; matcher "
      << r.matcher.calls << " k-NN searches, " << r.matcher.items << " neighbours equal. 0 mismatches.\n"
      << "Fabric time (simulated, twin cycles at " << clock / 1e6 << " MHz): detector " << r.orb.fabric_cycles
      << " cycles (" << Ms(r.orb.fabric_seconds()) << " ms, " << Ms(r.orb.calls ? r.orb.fabric_seconds() / r.orb.calls : 0)
      << " ms per call), matcher " << r.matcher.fabric_cycles << " cycles (" << Ms(r.matcher.fabric_seconds())
      << " ms, " << Ms(r.matcher.calls ? r.matcher.fabric_seconds() / r.matcher.calls : 0) << " ms per call).\n\n";
  } else {
    o << "--accel off: the software pipeline only; nothing was cosimulated.\n\n";
  }
  o << "```\n" << sfm::FormatReport(r.sfm) << "```\n\n";
  char buf[256];
  std::snprintf(buf, sizeof(buf), "Wall time of this run (host, loaded machine): rendering %.1f s, SfM %.1f s, total %.1f s.\n\n",
                r.synth_seconds, r.sfm_seconds, r.total_seconds);
  o << buf
    << "Files: sequence/ (rendered frames, groundtruth.txt, calibration.yaml), trajectory.tum, trajectory.kitti,\n"
       "trajectory.png (estimate after Sim(3) alignment vs ground truth), map.ply, stages.csv, stages.json, stages.png,\n"
       "matches.png, frames.csv, report.txt, demo.md.\n";
  return o.str();
}

}  // namespace covis::pipeline
