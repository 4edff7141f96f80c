# Matcher (sw/match): golden k-NN == cv::BFMatcher, bf engine == golden, filters, covis::Matcher.
covis_add_gtest(match_test
  SOURCES match/real_descriptors.cc
          match/knn_golden_test.cc
          match/bf_engine_test.cc
          match/quantize_test.cc
          match/knn_filters_test.cc
          match/matcher_test.cc
  LIBS covis_match
  LABELS unit
  TIMEOUT 300)

# The same on real SHOT352 descriptors (needs covis_recognize for SHOT; PCL's tutorial pair).
covis_add_gtest(match_shot_test
  SOURCES match/quantize_shot_test.cc
  LIBS covis_match covis_recognize
  LABELS unit
  TIMEOUT 300)
