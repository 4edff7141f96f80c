// orb_quality: the quality tables of covis::Orb against cv::ORB on the real data (markdown on stdout).
//   oxford-graf 1->2, 1->3, 1->4 (nfeatures 1000 and 2000): correct ratio-0.8 matches under the true H, and the
//   error of the RANSAC homography; kitti07-mini pairs (i, i+1) and (i, i+5), i = 0, 8, ..., 152: median relative
//   rotation error of E-RANSAC + recoverPose; Hamming distances between covis and cv::ORB descriptors at the same
//   (cv::ORB's) keypoints.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>

#include <opencv2/core/utility.hpp>

#include "sw/core/data_dir.h"
#include "sw/core/error.h"
#include "sw/core/image_io.h"
#include "sw/orb/orb.h"
#include "sw/orb/orb_quality.h"

namespace {

int g_seeds = 25;  // repeated-seed protocol (orb_quality.h); the single classic run is printed beside it

std::string Kitti(int frame) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "kitti07-mini/image_0/%06d.png", frame);
  return buf;
}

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

void Graf() {
  const cv::Mat g1 = Load("oxford-graf/graf1.png");
  std::cout << "### oxford-graf, ratio 0.8, correct = reprojection error < 3 px under H1toNp\n\n"
            << "| nfeatures | pair | covis correct / matches | cv::ORB correct / matches | ratio | H error covis (px) | "
               "H error cv::ORB (px) | H error covis, median of " << g_seeds << " seeds | H error cv::ORB, median of "
            << g_seeds << " seeds |\n|---|---|---|---|---|---|---|---|---|\n";
  for (int n : {1000, 2000}) {
    int sum_ours = 0, sum_theirs = 0;
    double worst = 1e9, sum_seeded_ours = 0, sum_seeded_theirs = 0;
    for (int k : {2, 3, 4}) {
      const cv::Mat gk = Load("oxford-graf/graf" + std::to_string(k) + ".png");
      const auto h_path = covis::FindDataFile("oxford-graf/H1to" + std::to_string(k) + "p");
      if (!h_path) throw covis::InputError("homography H1to" + std::to_string(k) + "p not found");
      const cv::Matx33d h = covis::LoadHomography(*h_path);
      auto ours = covis::Orb::create(n, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20, "sw");
      auto theirs = cv::ORB::create(n);
      const auto qo = covis::EvaluateHomographyPair(*ours, g1, gk, h);
      const auto qt = covis::EvaluateHomographyPair(*theirs, g1, gk, h);
      const auto so = covis::EvaluateHomographyPair(*ours, g1, gk, h, 0.8, 3.0, g_seeds);
      const auto st = covis::EvaluateHomographyPair(*theirs, g1, gk, h, 0.8, 3.0, g_seeds);
      sum_seeded_ours += so.homography_error_px;
      sum_seeded_theirs += st.homography_error_px;
      sum_ours += qo.correct;
      sum_theirs += qt.correct;
      const double ratio = qt.correct ? static_cast<double>(qo.correct) / qt.correct : 0;
      worst = std::min(worst, ratio);
      std::printf("| %d | 1->%d | %d / %d | %d / %d | %.1f %% | %.2f | %.2f | %.2f | %.2f |\n", n, k, qo.correct,
                  qo.matches, qt.correct, qt.matches, 100 * ratio, qo.homography_error_px, qt.homography_error_px,
                  so.homography_error_px, st.homography_error_px);
    }
    std::printf("| %d | sum | %d | %d | %.1f %% (worst pair %.1f %%) | | | %.2f | %.2f |\n", n, sum_ours, sum_theirs,
                100.0 * sum_ours / std::max(sum_theirs, 1), 100 * worst, sum_seeded_ours, sum_seeded_theirs);
  }
  std::cout << "\n";
}

void KittiTable(int stride, int max_pairs) {
  const auto poses_path = covis::FindDataFile("kitti07-mini/poses.txt");
  if (!poses_path) throw covis::InputError("kitti07-mini/poses.txt not found");
  const auto poses = covis::LoadKittiPoses(*poses_path);
  const cv::Matx33d K(707.0912, 0, 601.8873, 0, 707.0912, 183.1104, 0, 0, 1);
  std::cout << "### kitti07-mini, up to " << max_pairs << " pairs per gap (i = 0, " << stride << ", 2*" << stride
            << ", ...), nfeatures 2000, ratio 0.8, "
               "findEssentialMat(RANSAC, 0.999, 1 px) + recoverPose\n\n"
            << "| gap | median rot. error covis (deg) | median rot. error cv::ORB (deg) | covis / cv::ORB | "
               "mean inliers covis | mean inliers cv::ORB | seeded: covis (deg) | seeded: cv::ORB (deg) | seeded: "
               "covis / cv::ORB |\n|---|---|---|---|---|---|---|---|---|\n";
  for (int gap : {1, 5}) {
    std::vector<double> eo, et, so, st;
    double io = 0, it = 0;
    for (int i = 0; i + gap < 160 && static_cast<int>(eo.size()) < max_pairs; i += stride) {
      const cv::Mat a = Load(Kitti(i)), b = Load(Kitti(i + gap));
      const cv::Matx33d r = covis::KittiRelativeRotation(poses[i], poses[i + gap]);
      auto ours = covis::Orb::create(2000, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20, "sw");
      auto theirs = cv::ORB::create(2000);
      const auto qo = covis::EvaluateRelativePose(*ours, a, b, K, r);
      const auto qt = covis::EvaluateRelativePose(*theirs, a, b, K, r);
      eo.push_back(qo.rotation_error_deg);
      et.push_back(qt.rotation_error_deg);
      // Seeded: per pair the median over g_seeds runs, then the median over pairs.
      so.push_back(covis::EvaluateRelativePose(*ours, a, b, K, r, 0.8, g_seeds).rotation_error_deg);
      st.push_back(covis::EvaluateRelativePose(*theirs, a, b, K, r, 0.8, g_seeds).rotation_error_deg);
      io += qo.inliers;
      it += qt.inliers;
    }
    const double mo = Median(eo), mt = Median(et);
    const double smo = Median(so), smt = Median(st);
    std::printf("| %d | %.4f | %.4f | %.3f | %.0f | %.0f | %.4f | %.4f | %.3f |\n", gap, mo, mt, mo / mt,
                io / eo.size(), it / et.size(), smo, smt, smo / smt);
  }
  std::cout << "\n";
}

void Hamming() {
  std::vector<std::string> names;
  for (int k = 1; k <= 6; ++k) names.push_back("oxford-graf/graf" + std::to_string(k) + ".png");
  names.push_back("opencv-box/box.png");
  names.push_back("opencv-box/box_in_scene.png");
  for (int f = 0; f < 160; f += 16) names.push_back(Kitti(f));
  std::vector<long> hist(257, 0);
  long total = 0;
  double sum = 0;
  for (const auto& name : names) {
    const cv::Mat gray = Load(name);
    auto theirs = cv::ORB::create(1000);
    std::vector<cv::KeyPoint> kps;
    cv::Mat dt;
    theirs->detectAndCompute(gray, cv::noArray(), kps, dt);
    std::vector<cv::KeyPoint> same = kps;
    cv::Mat dour;
    covis::Orb::create(1000, 1.2f, 8, 31, 0, 2, cv::ORB::HARRIS_SCORE, 31, 20, "sw")->compute(gray, same, dour);
    if (same.size() != kps.size()) throw std::runtime_error("covis::Orb dropped some of cv::ORB's keypoints");
    const auto h = covis::RowHammingHistogram(dour, dt);
    for (int d = 0; d <= 256; ++d) {
      hist[d] += h[d];
      total += h[d];
      sum += static_cast<double>(d) * h[d];
    }
  }
  std::cout << "### Hamming distance covis vs cv::ORB descriptors at cv::ORB's keypoints (nfeatures 1000; graf1-6, "
               "box, box_in_scene, 10 KITTI frames; "
            << total << " descriptors; mean " << sum / total << " bits)\n\n| distance | 0 | 1-2 | 3-4 | 5-8 | 9-16 | 17-32 | 33-64 | > 64 |\n|---|---|---|---|---|---|---|---|---|\n| share |";
  const int edges[] = {0, 1, 3, 5, 9, 17, 33, 65, 257};
  for (int b = 0; b < 8; ++b) {
    long c = 0;
    for (int d = edges[b]; d < edges[b + 1]; ++d) c += hist[d];
    std::printf(" %.1f %% |", 100.0 * c / total);
  }
  std::cout << "\n\n";
}

}  // namespace

// --kitti-all adds the KITTI table over every frame pair (155+ per gap), to show how much of a 20-pair median is
// RANSAC noise. --seeds N sets the repeated-seed protocol's run count (default 25).
int main(int argc, char** argv) {
  cv::setNumThreads(1);
  bool kitti_all = false;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--kitti-all") {
      kitti_all = true;
    } else if (arg == "--seeds" && i + 1 < argc) {
      g_seeds = std::atoi(argv[++i]);
    } else {
      std::cerr << "usage: orb_quality [--kitti-all] [--seeds N]\n";
      return 2;
    }
  }
  if (g_seeds < 1) {
    std::cerr << "orb_quality: --seeds must be >= 1\n";
    return 2;
  }
  try {
    Graf();
    KittiTable(8, 20);
    if (kitti_all) KittiTable(1, 1000);
    Hamming();
  } catch (const std::exception& e) {
    std::cerr << "orb_quality: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
