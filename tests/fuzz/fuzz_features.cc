// The feature files of `covis orb --save` read back (covis::ReadOrbFeatures): cv::FileStorage parses the YAML,
// covis checks the nodes. Any bytes give keypoints and descriptors or an InputError.
#include <vector>

#include <opencv2/core.hpp>

#include "sw/core/error.h"
#include "sw/orb/orb_features_io.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const auto path = covis::fuzz::WriteScratch("features.yml", covis::fuzz::AsText(data, size));
  try {
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    covis::ReadOrbFeatures(path, &keypoints, &descriptors);
  } catch (const covis::InputError&) {
  }
  return 0;
}
