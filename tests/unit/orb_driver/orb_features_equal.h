#pragma once
// Bit-for-bit comparison of two ORB results (keypoints with every integer field, descriptors byte by byte), with
// the first difference as the failure message.

#include <gtest/gtest.h>

#include <cstring>

#include "sw/orb/orb_golden.h"

namespace covis::test {

inline ::testing::AssertionResult OrbFeaturesEqual(const OrbFeatures& got, const OrbFeatures& expected) {
  if (got.keypoints.size() != expected.keypoints.size()) {
    return ::testing::AssertionFailure() << got.keypoints.size() << " keypoints, expected " << expected.keypoints.size();
  }
  for (size_t i = 0; i < got.keypoints.size(); ++i) {
    const OrbKeypoint& a = got.keypoints[i];
    const OrbKeypoint& b = expected.keypoints[i];
    if (!(a == b)) {
      return ::testing::AssertionFailure()
             << "keypoint " << i << ": level " << a.level << " (" << a.x << ", " << a.y << ") fast " << int(a.fast_score)
             << " harris " << a.harris << " m " << a.moments.m10 << "," << a.moments.m01 << " bin " << a.angle_bin
             << "; expected level " << b.level << " (" << b.x << ", " << b.y << ") fast " << int(b.fast_score)
             << " harris " << b.harris << " m " << b.moments.m10 << "," << b.moments.m01 << " bin " << b.angle_bin;
    }
  }
  if (got.descriptors.rows != expected.descriptors.rows || got.descriptors.cols != expected.descriptors.cols ||
      got.descriptors.type() != expected.descriptors.type()) {
    return ::testing::AssertionFailure() << "descriptor matrix " << got.descriptors.rows << "x" << got.descriptors.cols
                                         << ", expected " << expected.descriptors.rows << "x" << expected.descriptors.cols;
  }
  for (int r = 0; r < got.descriptors.rows; ++r) {
    if (std::memcmp(got.descriptors.ptr(r), expected.descriptors.ptr(r), got.descriptors.cols) != 0) {
      return ::testing::AssertionFailure() << "descriptor row " << r << " differs";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace covis::test
