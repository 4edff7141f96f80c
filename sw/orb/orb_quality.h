#pragma once

#include <filesystem>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>

namespace covis {

// Matching quality of a Feature2D on one image pair with a known homography (Oxford affine protocol): 2-NN brute
// force Hamming matching img1 -> img2 with Lowe's ratio test; a match is correct when H maps its img1 point within
// `tolerance_px` of its img2 point. The estimated homography is findHomography(RANSAC, 3 px) on the ratio matches;
// its error is the mean distance between H_est and H_true images of img1's four corners (+inf if it fails).
//
// `seeds` chooses how the robust fit is run. 0: one classic cv::RANSAC run (OpenCV seeds its generator with a
// constant, so which samples it draws still depends on the match list: one draw per extractor, not comparable noise).
// > 0: the repeated-seed protocol: USAC with a uniform sampler, RANSAC scoring, no local optimisation, the same
// threshold and confidence and the classic iteration cap, run with generator states 1..seeds on the same matches;
// the error is the median over the runs (a failed run counts as +inf).
struct HomographyPairQuality {
  int keypoints1 = 0;
  int keypoints2 = 0;
  int matches = 0;
  int correct = 0;
  double homography_error_px = 0;
};
HomographyPairQuality EvaluateHomographyPair(cv::Feature2D& features, const cv::Mat& image1, const cv::Mat& image2,
                                             const cv::Matx33d& h_true, double ratio = 0.8, double tolerance_px = 3.0,
                                             int seeds = 0);

// A 3x3 row-major homography as the Oxford data stores it (H1toNp); InputError naming the file if unreadable.
cv::Matx33d LoadHomography(const std::filesystem::path& path);

// Relative rotation error of E-RANSAC + recoverPose on a frame pair: findEssentialMat(RANSAC, 0.999, 1 px) and
// recoverPose on the ratio-test matches, error = angle of R_est^T R_true in degrees (+inf if E fails). `seeds` as
// for EvaluateHomographyPair (USAC, 1 px, 0.999, 1000 iterations per seed; median error, mean inliers).
struct RelativePoseQuality {
  int matches = 0;
  int inliers = 0;
  double rotation_error_deg = 0;
};
RelativePoseQuality EvaluateRelativePose(cv::Feature2D& features, const cv::Mat& image1, const cv::Mat& image2,
                                         const cv::Matx33d& K, const cv::Matx33d& r_true, double ratio = 0.8,
                                         int seeds = 0);

// The ratio-test correspondences of two described images: BFMatcher(NORM_HAMMING) 2-NN of image 1's descriptors in
// image 2's, kept when d1 < ratio * d2; p1[k] and p2[k] are the matched keypoints' positions.
struct RatioMatches {
  std::vector<cv::Point2f> p1, p2;
};
RatioMatches MatchWithRatio(const std::vector<cv::KeyPoint>& keypoints1, const cv::Mat& descriptors1,
                            const std::vector<cv::KeyPoint>& keypoints2, const cv::Mat& descriptors2,
                            double ratio = 0.8);

// The seeded relative-pose runs of EvaluateRelativePose on given matches, one per generator state
// first_seed .. first_seed + count - 1 (each > 0): rotation error in degrees (+inf when E fails or there are fewer
// than 5 matches) and, if `inliers` is given, recoverPose's inlier count per run. The caller can cache the matches
// and repeat only this step with other seeds.
std::vector<double> SeededRotationErrors(const RatioMatches& matches, const cv::Matx33d& K, const cv::Matx33d& r_true,
                                         int first_seed, int count, std::vector<int>* inliers = nullptr);

// KITTI poses.txt: one 3x4 row-major camera-to-world matrix per line; InputError naming the file/line if malformed.
std::vector<cv::Matx34d> LoadKittiPoses(const std::filesystem::path& path);
// Rotation taking camera-i coordinates to camera-j coordinates: R_j^T R_i.
cv::Matx33d KittiRelativeRotation(const cv::Matx34d& pose_i, const cv::Matx34d& pose_j);

// Histogram of Hamming distances between row i of `a` and row i of `b` (both N x 32 CV_8U): entry d counts the rows
// at distance d, d = 0..256.
std::vector<int> RowHammingHistogram(const cv::Mat& a, const cv::Mat& b);

}  // namespace covis
