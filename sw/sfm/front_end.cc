#include "sw/sfm/front_end.h"

#include <chrono>

#include "sw/accel/accelerator.h"
#include "sw/core/error.h"
#include "sw/match/matcher.h"
#include "sw/orb/orb.h"
#include "sw/core/cpu_clock.h"

namespace covis::sfm {

void FrontEndOptions::Check() const {
  if (num_features < 50 || num_features > 100000) throw InputError("front end: num_features must be in [50, 100000]");
  if (!(scale_factor > 1.0f && scale_factor < 2.0f)) throw InputError("front end: scale_factor must be in (1, 2)");
  if (levels < 1 || levels > 16) throw InputError("front end: levels must be in [1, 16]");
  if (fast_threshold < 1 || fast_threshold > 254) throw InputError("front end: fast_threshold must be in [1, 254]");
  if (!(ratio > 0 && ratio <= 1)) throw InputError("front end: ratio must be in (0, 1]");
  if (max_hamming < 1 || max_hamming > 256) throw InputError("front end: max_hamming must be in [1, 256]");
  if (knn < 2 || knn > match::kMaxK) {
    throw InputError("front end: knn must be in [2, " + std::to_string(match::kMaxK) + "] (the ratio test needs two)");
  }
}

FrontEndBackend ParseBackend(const std::string& name) {
  if (name == "off" || name == "none" || name == "cpu") return FrontEndBackend::kOff;
  if (name == "auto") return FrontEndBackend::kAuto;
  if (name == "sim") return FrontEndBackend::kSim;
  if (name == "board") return FrontEndBackend::kBoard;
  throw InputError("--accel must be auto, board, sim or off, got '" + name + "'");
}

const char* BackendName(FrontEndBackend backend) {
  switch (backend) {
    case FrontEndBackend::kOff: return "off";
    case FrontEndBackend::kAuto: return "auto";
    case FrontEndBackend::kSim: return "sim";
    case FrontEndBackend::kBoard: return "board";
  }
  return "?";
}

namespace {

accel::Backend AccelBackendOf(FrontEndBackend b) {
  switch (b) {
    case FrontEndBackend::kOff: return accel::Backend::kOff;
    case FrontEndBackend::kAuto: return accel::Backend::kAuto;
    case FrontEndBackend::kSim: return accel::Backend::kSim;
    case FrontEndBackend::kBoard: return accel::Backend::kBoard;
  }
  return accel::Backend::kOff;
}

std::shared_ptr<accel::Accelerator> MakeAccelerator(const FrontEndOptions& o) {
  accel::AccelOptions a = o.accel;
  a.backend = AccelBackendOf(o.backend);
  return a.backend == accel::Backend::kOff ? nullptr : accel::Accelerator::Create(a);
}

cv::Ptr<Orb> MakeOrb(const FrontEndOptions& o, const std::shared_ptr<accel::Accelerator>& accelerator) {
  OrbOptions orb;
  orb.nfeatures = o.num_features;
  orb.scale_factor = o.scale_factor;
  orb.nlevels = o.levels;
  orb.fast_threshold = o.fast_threshold;
  if (accelerator) {
    orb.accel = accelerator->options();
  } else {
    orb.accel.backend = accel::Backend::kOff;
  }
  return Orb::create(orb, accelerator);
}

cv::Ptr<match::Matcher> MakeMatcher(const std::shared_ptr<accel::Accelerator>& accelerator) {
  match::MatcherOptions m;
  m.accel = accelerator->options();
  m.norm = cv::NORM_HAMMING;
  return match::Matcher::Create(m, accelerator);
}

cv::Ptr<match::Matcher> MakeSoftwareMatcher() {
  match::MatcherOptions m;
  m.accel.backend = accel::Backend::kOff;
  m.norm = cv::NORM_HAMMING;
  return match::Matcher::Create(m);
}

// A matcher backend that is not in the build only shows at train(): probe it once on a tiny real-shaped set.
void ProbeMatcher(match::Matcher& matcher, int k) {
  cv::Mat train(8, 32, CV_8U), query(2, 32, CV_8U);
  cv::randu(train, 0, 256);
  cv::randu(query, 0, 256);
  std::vector<std::vector<cv::DMatch>> knn;
  matcher.clear();
  matcher.add(std::vector<cv::Mat>{train});
  matcher.train();
  matcher.knnMatch(query, knn, k);
  matcher.clear();
}

}  // namespace

FrontEnd CreateFrontEnd(const FrontEndOptions& options) {
  options.Check();
  FrontEnd fe;
  const bool wants_accel = options.backend == FrontEndBackend::kSim || options.backend == FrontEndBackend::kBoard;
  // One accelerator for the front end's kernels: on the board they share its DMA memory, and its record of the
  // calls says in the reports what ran.
  fe.accelerator = MakeAccelerator(options);
  const cv::Ptr<Orb> orb = MakeOrb(options, fe.accelerator);
  fe.detector = orb;
  fe.detector_name = "covis::Orb(" + orb->backendName() + ")";
  const std::string orb_backend = orb->backendName();
  if (orb_backend == "sim" || orb_backend == "board") {
    fe.detector_run = [orb] { return orb->last_run(); };
  } else if (wants_accel && fe.detector_note.empty()) {
    fe.detector_note = "ORB accelerator not available (backend " + orb_backend + ")";
  }

  cv::Ptr<match::Matcher> matcher = fe.accelerator ? MakeMatcher(fe.accelerator) : MakeSoftwareMatcher();
  if (fe.accelerator) {
    ProbeMatcher(*matcher, options.knn);
    // No matcher on the fabric (auto without a board, a board without it, a fault): the run counts as software.
    if (matcher->ActiveBackend() == "bf") matcher = MakeSoftwareMatcher();
  }
  fe.matcher = matcher;
  fe.matcher_name = "covis::Matcher(" + match::BackendName(matcher->options()) + ")";
  const bool software_matcher = matcher->options().accel.backend == accel::Backend::kOff;
  if (wants_accel && software_matcher) fe.matcher_note = "matcher accelerator not available";
  if (!software_matcher) fe.matcher_run = [matcher] { return matcher->last_run(); };
  return fe;
}

std::vector<cv::DMatch> GatedRatioMatch(const std::vector<std::vector<cv::DMatch>>& knn, int k, int train_rows,
                                        const std::function<bool(int, int)>& gate, double ratio, int max_hamming,
                                        GateStats* stats) {
  std::vector<cv::DMatch> good;
  std::vector<int> owner(static_cast<size_t>(std::max(train_rows, 0)), -1);
  GateStats local;
  for (const auto& list : knn) {
    if (list.empty()) continue;
    // A full list may hide gated rows beyond its k-th neighbour; a shorter one is all its search had.
    const bool complete = static_cast<int>(list.size()) < k;
    ++local.queries;
    const cv::DMatch* best = nullptr;
    const cv::DMatch* second = nullptr;
    for (const cv::DMatch& m : list) {
      if (gate && !gate(m.queryIdx, m.trainIdx)) continue;
      if (!best) {
        best = &m;
      } else {
        second = &m;
        break;
      }
    }
    // No gated neighbour among the k nearest: the best gated row (if any) is farther than the k-th, undecided.
    if (!best) {
      if (!complete && list.back().distance <= max_hamming) ++local.undecidable;
      continue;
    }
    if (best->distance > max_hamming) continue;
    if (second) {
      if (best->distance > ratio * second->distance) continue;
    } else if (!complete) {
      // The second gated row lies beyond the list: its distance is at least the last one's.
      if (best->distance > ratio * list.back().distance) {
        ++local.undecidable;
        continue;
      }
    }
    const int t = best->trainIdx;
    if (owner[t] < 0) {
      owner[t] = static_cast<int>(good.size());
      good.push_back(*best);
    } else if (good[owner[t]].distance > best->distance) {
      good[owner[t]] = *best;
    }
  }
  local.accepted = static_cast<int>(good.size());
  if (stats) {
    stats->queries += local.queries;
    stats->accepted += local.accepted;
    stats->undecidable += local.undecidable;
  }
  return good;
}

std::vector<std::vector<cv::DMatch>> KnnMatch(FrontEnd& front_end, const cv::Mat& query, const cv::Mat& train, int k,
                                              double* seconds, double* fabric_seconds) {
  std::vector<std::vector<cv::DMatch>> knn;
  if (query.empty() || train.empty()) return knn;
  const auto t0 = ProcessCpuClock::now();
  front_end.matcher->clear();
  front_end.matcher->add(std::vector<cv::Mat>{train});
  front_end.matcher->train();
  front_end.matcher->knnMatch(query, knn, k);
  if (seconds) *seconds += std::chrono::duration<double>(ProcessCpuClock::now() - t0).count();
  if (fabric_seconds && front_end.matcher_run) {
    const AccelRunStats s = front_end.matcher_run();
    if (s.ran_on_fabric()) *fabric_seconds += s.fabric_seconds();
  }
  return knn;
}

}  // namespace covis::sfm
