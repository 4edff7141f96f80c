#pragma once

#include <functional>
#include <string>
#include <vector>

#include <opencv2/features2d.hpp>

#include "sw/accel/accel_options.h"
#include "sw/core/accel_stats.h"

namespace covis::sfm {

// Where the front-end kernels (ORB extraction, descriptor k-NN) run; the CLI's --accel auto|board|sim|off.
//   off   - covis::Orb golden model + covis::match::Matcher bf engine (host CPU);
//   auto  - the board's accelerators when present, otherwise software (never the twin);
//   sim   - the Verilator twin of the PL (fabric cycles), for the accelerated column of the per-stage table;
//   board - the Zynq's accelerators.
// A requested accelerator that does not exist (yet) leaves that kernel on software and says why in the FrontEnd's
// notes; it is never reported as accelerated.
enum class FrontEndBackend { kOff, kAuto, kSim, kBoard };
FrontEndBackend ParseBackend(const std::string& name);  // off|auto|sim|board ("none", "cpu" = off)
const char* BackendName(FrontEndBackend backend);

struct FrontEndOptions {
  FrontEndBackend backend = FrontEndBackend::kOff;
  // The accelerators' settings (timeout, reset line, board paths, twin); `backend` says where the kernels run.
  accel::AccelOptions accel;
  int num_features = 2000;      // the figure the anchors measured cv::ORB with on KITTI
  float scale_factor = 1.2f;    // cv::ORB defaults: 8 levels, 1.2, FAST threshold 20, 31 px patch (all covis::Orb takes)
  int levels = 8;
  int fast_threshold = 20;
  double ratio = 0.8;           // Lowe's ratio; ambiguous matches along repeated texture are dropped
  int max_hamming = 64;         // a quarter of the 256 bits: beyond it two ORB descriptors are unrelated
  // Neighbours per query of the unrestricted k-NN the gates select from (see GatedRatioMatch); 4 is the matcher's
  // maximum and keeps the fraction of undecidable queries small.
  int knn = 4;
  void Check() const;
};

// The feature detector and the descriptor matcher of a run, with where each ran.
struct FrontEnd {
  cv::Ptr<cv::Feature2D> detector;
  cv::Ptr<cv::DescriptorMatcher> matcher;
  std::string detector_name, matcher_name;
  // What the last detectAndCompute / knnMatch call cost (backend, fabric cycles, clock). Empty = software only.
  std::function<AccelRunStats()> detector_run, matcher_run;
  // Why a requested accelerator is not in use (empty when it is, or when none was requested).
  std::string detector_note, matcher_note;
};

// covis::Orb + covis::match::Matcher on the backend `options` names. Accelerators that are not available are
// replaced by software with a note; bad options throw InputError.
FrontEnd CreateFrontEnd(const FrontEndOptions& options);

// Matches of query rows against train rows that pass a gate (e.g. "within 15 px of the predicted projection" or
// "within 2 px of the epipolar line"), from ONE unrestricted k-NN search, so that the search itself can run on an
// accelerator that has no masks. For each query the best gated neighbour in its k-NN list is the best gated train
// row overall; the ratio test uses the second gated neighbour, or, when the list holds no second one, the k-th
// distance as a lower bound of it. A query whose decision needs a row beyond its k-th neighbour is dropped
// (conservative: a match is never accepted that the exact gated search would reject). A list shorter than `k`
// holds every row its search saw. Each train row (index < train_rows) answers at most one query (the closest).
// `gate` empty = no gate.
struct GateStats {
  int queries = 0, accepted = 0, undecidable = 0;
};
std::vector<cv::DMatch> GatedRatioMatch(const std::vector<std::vector<cv::DMatch>>& knn, int k, int train_rows,
                                        const std::function<bool(int query, int train)>& gate, double ratio,
                                        int max_hamming, GateStats* stats = nullptr);

// The k-NN of `query` against `train` through the front end's matcher, unrestricted (train-set form: the train
// set is uploaded once per call). Adds the host CPU time to *seconds and the fabric time of the call to
// *fabric_seconds (when the matcher ran on an accelerator; 0 otherwise).
std::vector<std::vector<cv::DMatch>> KnnMatch(FrontEnd& front_end, const cv::Mat& query, const cv::Mat& train, int k,
                                              double* seconds, double* fabric_seconds);

}  // namespace covis::sfm
