// orb_pattern_experiment: the "learned vs rotationally symmetric pattern" comparison behind the contract, in software
// only. Same keypoints and angle bins (the golden model's), same blurred levels; only the 256 tests differ:
//   learned: the contract (rBRIEF of the ORB paper, steered through the 64 x 256 rotated table);
//   symmetric L: 256 / L base pairs (the first tests of the learned pattern), each rotated to L equally spaced
//     angles; steering by angle bin b is then a cyclic shift of every orbit's L bits by round(b * L / 64), so the
//     descriptor engine computes one fixed set of 256 tests and rotates bits: no rotated-test ROM.
// --angles-only: the contract against the golden model with a finer integer angle quantiser (fine_angle_orb.h).
// Prints markdown: graf correct matches / homography error (nfeatures 1000) and KITTI median rotation error.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include <opencv2/core/utility.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/orb/gaussian_blur7.h"
#include "sw/orb/orb.h"
#include "sw/orb/orb_golden.h"
#include "sw/orb/orb_pyramid.h"
#include "sw/orb/orb_quality.h"
#include "sw/orb/steered_brief.h"
#include "tests/bench/orb/cv_orb_binned.h"
#include "tests/bench/orb/fine_angle_orb.h"

namespace {

using covis::bench::CvOrbBinned;
using Table = std::array<covis::SteeredPattern, covis::kOrbAngleBins>;

Table SymmetricTable(int orbit) {
  Table table{};
  const int bases = 256 / orbit;
  for (int bin = 0; bin < covis::kOrbAngleBins; ++bin) {
    const int shift = static_cast<int>(std::lround(bin * orbit / static_cast<double>(covis::kOrbAngleBins))) % orbit;
    for (int o = 0; o < bases; ++o) {
      for (int k = 0; k < orbit; ++k) {
        const double t = 2.0 * M_PI * ((k + shift) % orbit) / orbit;
        const double c = std::cos(t), s = std::sin(t);
        const int8_t* p = covis::kOrbLearnedPattern[o];
        covis::SteeredTest& out = table[bin][o * orbit + k];
        out.dx1 = static_cast<int8_t>(std::lround(p[0] * c - p[1] * s));
        out.dy1 = static_cast<int8_t>(std::lround(p[0] * s + p[1] * c));
        out.dx2 = static_cast<int8_t>(std::lround(p[2] * c - p[3] * s));
        out.dy2 = static_cast<int8_t>(std::lround(p[2] * s + p[3] * c));
      }
    }
  }
  return table;
}

// Golden keypoints, descriptors from `table` (nullptr: the contract's own descriptors).
class PatternOrb : public cv::Feature2D {
 public:
  PatternOrb(int nfeatures, const Table* table) : table_(table) { options_.nfeatures = nfeatures; }
  void detectAndCompute(cv::InputArray image, cv::InputArray mask, std::vector<cv::KeyPoint>& keypoints,
                        cv::OutputArray descriptors, bool use_provided) override {
    if (use_provided) throw covis::InputError("PatternOrb: provided keypoints are not supported");
    const cv::Mat gray = image.getMat();
    const covis::OrbFeatures f = covis::ExtractOrbGolden(gray, mask.getMat(), options_);
    keypoints.clear();
    for (const auto& kp : f.keypoints) keypoints.push_back(covis::ToCvKeyPoint(kp, options_));
    if (table_ == nullptr) {
      f.descriptors.copyTo(descriptors);
      return;
    }
    const auto pyramid = covis::BuildOrbPyramid(gray, options_);
    std::vector<cv::Mat> blurred(pyramid.size());
    cv::Mat out(static_cast<int>(f.keypoints.size()), 32, CV_8UC1);
    for (size_t i = 0; i < f.keypoints.size(); ++i) {
      const auto& kp = f.keypoints[i];
      if (blurred[kp.level].empty()) blurred[kp.level] = covis::GaussianBlur7(pyramid[kp.level]);
      const cv::Mat& b = blurred[kp.level];
      const auto& tests = (*table_)[kp.angle_bin];
      uint8_t* d = out.ptr<uint8_t>(static_cast<int>(i));
      for (int byte = 0; byte < 32; ++byte) {
        uint32_t v = 0;
        for (int j = 0; j < 8; ++j) {
          const auto& t = tests[8 * byte + j];
          v |= static_cast<uint32_t>(b.at<uint8_t>(kp.y + t.dy1, kp.x + t.dx1) < b.at<uint8_t>(kp.y + t.dy2, kp.x + t.dx2)) << j;
        }
        d[byte] = static_cast<uint8_t>(v);
      }
    }
    out.copyTo(descriptors);
  }
  int descriptorSize() const override { return 32; }
  int descriptorType() const override { return CV_8U; }
  int defaultNorm() const override { return cv::NORM_HAMMING; }

 private:
  covis::OrbOptions options_;
  const Table* table_;
};

cv::Mat Load(const std::string& relative) {
  const auto path = covis::FindDataFile(relative);
  if (!path) throw covis::InputError(relative + " not found under " + covis::DataDir().string());
  return covis::LoadGray8(*path);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);
  // usage: orb_pattern_experiment [SEEDS] [--bins-only | --angles-only]
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  const std::string mode = argc > 2 ? argv[2] : "";
  if (seeds < 1 || (!mode.empty() && mode != "--bins-only" && mode != "--angles-only")) {
    std::cerr << "usage: orb_pattern_experiment [SEEDS >= 1] [--bins-only | --angles-only]\n";
    return 2;
  }
  try {
    const Table sym64 = SymmetricTable(64), sym32 = SymmetricTable(32), sym16 = SymmetricTable(16);
    struct Variant {
      const char* name;
      const Table* table;
      int cv_orb;  // 0: covis keypoints + `table`; 1: cv::ORB; 2: cv::ORB with angles rounded to `bins` bins;
                   // 3: the golden model with a `bins`-bin integer angle quantiser (fine_angle_orb.h, experiment)
      int bins;
    };
    const Variant all[] = {{"learned (contract)", nullptr, 0, 0},
                           {"symmetric, 4 orbits x 64", &sym64, 0, 0},
                           {"symmetric, 8 orbits x 32", &sym32, 0, 0},
                           {"symmetric, 16 orbits x 16", &sym16, 0, 0},
                           {"reference: cv::ORB", nullptr, 1, 0},
                           {"reference: cv::ORB, angles rounded to 64 bins", nullptr, 2, 64},
                           {"reference: cv::ORB, angles rounded to 128 bins", nullptr, 2, 128},
                           {"reference: cv::ORB, angles rounded to 256 bins", nullptr, 2, 256},
                           {"experiment: learned, 128-bin integer angle", nullptr, 3, 128},
                           {"experiment: learned, 256-bin integer angle", nullptr, 3, 256}};
    // --bins-only: just the rounded cv::ORB rows (how much each angle resolution costs, without the rest);
    // --angles-only: the contract, the finer integer quantisers and cv::ORB (graf parity of the angle experiment).
    std::vector<Variant> variants;
    for (const Variant& v : all) {
      const bool keep = mode.empty() ? v.cv_orb != 3
                        : mode == "--bins-only" ? v.cv_orb == 2
                                                : (v.cv_orb == 3 || v.cv_orb == 1 || (v.cv_orb == 0 && !v.table));
      if (keep) variants.push_back(v);
    }
    auto make = [](const Variant& v, int nfeatures) -> std::unique_ptr<cv::Feature2D> {
      if (v.cv_orb == 3) return std::make_unique<covis::bench::FineAngleOrb>(nfeatures, v.bins);
      if (v.cv_orb) return std::make_unique<CvOrbBinned>(nfeatures, v.cv_orb == 2 ? v.bins : 0);
      return std::make_unique<PatternOrb>(nfeatures, v.table);
    };
    const cv::Mat g1 = Load("oxford-graf/graf1.png");
    std::vector<cv::Mat> gk;
    std::vector<cv::Matx33d> hk;
    for (int k : {2, 3, 4}) {
      gk.push_back(Load("oxford-graf/graf" + std::to_string(k) + ".png"));
      hk.push_back(covis::LoadHomography(*covis::FindDataFile("oxford-graf/H1to" + std::to_string(k) + "p")));
    }
    const auto poses = covis::LoadKittiPoses(*covis::FindDataFile("kitti07-mini/poses.txt"));
    const cv::Matx33d K(707.0912, 0, 601.8873, 0, 707.0912, 183.1104, 0, 0, 1);
    std::printf("| pattern | graf 1->2 correct | 1->3 | 1->4 | sum | H error sum (px, median of %d seeds) | KITTI gap 1 "
                "median rot. err (deg) | gap 5 |\n|---|---|---|---|---|---|---|---|\n", seeds);
    for (const Variant& v : variants) {
      const auto graf_ptr = make(v, 1000);
      cv::Feature2D& graf_orb = *graf_ptr;
      int correct[3];
      double h_sum = 0;
      for (int k = 0; k < 3; ++k) {
        const auto q = covis::EvaluateHomographyPair(graf_orb, g1, gk[k], hk[k], 0.8, 3.0, seeds);
        correct[k] = q.correct;
        h_sum += q.homography_error_px;
      }
      const auto kitti_ptr = make(v, 2000);
      cv::Feature2D& kitti_orb = *kitti_ptr;
      double med[2];
      for (int g = 0; g < 2; ++g) {
        const int gap = g == 0 ? 1 : 5;
        std::vector<double> errors;
        for (int i = 0; i + gap < 160 && errors.size() < 20; i += 8) {
          char a[64], b[64];
          std::snprintf(a, sizeof(a), "kitti07-mini/image_0/%06d.png", i);
          std::snprintf(b, sizeof(b), "kitti07-mini/image_0/%06d.png", i + gap);
          errors.push_back(covis::EvaluateRelativePose(kitti_orb, Load(a), Load(b), K,
                                                       covis::KittiRelativeRotation(poses[i], poses[i + gap]), 0.8,
                                                       seeds)
                               .rotation_error_deg);
        }
        med[g] = Median(errors);
      }
      std::printf("| %s | %d | %d | %d | %d | %.2f | %.4f | %.4f |\n", v.name, correct[0], correct[1], correct[2],
                  correct[0] + correct[1] + correct[2], h_sum, med[0], med[1]);
      std::fflush(stdout);
    }
  } catch (const std::exception& e) {
    std::cerr << "orb_pattern_experiment: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
