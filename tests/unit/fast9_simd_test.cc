// DetectFast9Simd against the plain definition on generated images of many shapes. Built three times (see
// tests/unit/fast.cmake): with the machine's intrinsics, with OpenCV's portable C++ emulation of the 128-bit
// intrinsics (CV_FORCE_SIMD128_CPP: the lane semantics every backend, NEON included, must have), and with the
// scalar fallback (COVIS_FAST9_SCALAR, the !CV_SIMD path).
#include "sw/fast/fast9_simd.h"

#include <string>

#include <gtest/gtest.h>

#include "sw/fast/fast9.h"

// One suite name per build so that ctest lists the three variants apart.
#if defined(COVIS_FAST9_SCALAR)
#define COVIS_FAST9_SUITE Fast9SimdScalarTest
constexpr bool kExpectScalar = true;
#elif defined(CV_FORCE_SIMD128_CPP)
#define COVIS_FAST9_SUITE Fast9SimdEmulatedTest
constexpr bool kExpectScalar = false;
#else
#define COVIS_FAST9_SUITE Fast9SimdTest
constexpr bool kExpectScalar = false;
#endif

namespace covis {
namespace {

// Guards against a build where the variant silently compiled the other path.
TEST(COVIS_FAST9_SUITE, CompiledPathIsTheIntendedOne) {
  if (kExpectScalar) {
    EXPECT_EQ(internal::Fast9SimdLanes(), 1);
  } else {
    EXPECT_GE(internal::Fast9SimdLanes(), 16);
  }
}

TEST(COVIS_FAST9_SUITE, EqualsReferenceOnNoiseOfManyShapes) {
  cv::RNG rng(31337);
  for (int w = 1; w <= 75; ++w) {
    for (int h : {1, 6, 7, 8, 12}) {
      cv::Mat img(h, w, CV_8UC1);
      rng.fill(img, cv::RNG::UNIFORM, 0, 256);
      for (int t : {0, 9, 60}) {
        ASSERT_EQ(internal::DetectFast9Simd(img, t), DetectFast9Reference(img, {t}))
            << w << "x" << h << " t=" << t;
      }
    }
  }
}

// Smooth images with blobs give plateaus of equal scores, where only a strict NMS keeps nothing.
TEST(COVIS_FAST9_SUITE, EqualsReferenceOnBlobsAndPlateaus) {
  cv::RNG rng(4);
  for (int round = 0; round < 6; ++round) {
    cv::Mat img(90, 110, CV_8UC1, cv::Scalar(rng.uniform(0, 256)));
    for (int i = 0; i < 40; ++i) {
      const int x = rng.uniform(0, 110), y = rng.uniform(0, 90), s = rng.uniform(1, 6);
      img(cv::Rect(x, y, s, s) & cv::Rect(0, 0, 110, 90)).setTo(rng.uniform(0, 256));
    }
    for (int t : {0, 1, 10, 40, 100, 200, 254, 255}) {
      ASSERT_EQ(internal::DetectFast9Simd(img, t), DetectFast9Reference(img, {t})) << "round " << round << " t=" << t;
    }
  }
}

TEST(COVIS_FAST9_SUITE, EqualsReferenceOnExtremes) {
  cv::RNG rng(8);
  cv::Mat img(40, 64, CV_8UC1);
  rng.fill(img, cv::RNG::UNIFORM, 0, 2);
  img *= 255;
  img.at<uint8_t>(20, 20) = 128;
  for (int t : {0, 1, 126, 127, 128, 254, 255}) {
    ASSERT_EQ(internal::DetectFast9Simd(img, t), DetectFast9Reference(img, {t})) << "t=" << t;
  }
}

}  // namespace
}  // namespace covis
