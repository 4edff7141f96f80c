# HLS C-simulation of the matcher kernel (hls/match) against the golden model (sw/match).
covis_add_gtest(hls_match_test
  SOURCES hls_match/match_accel_test.cc match/real_descriptors.cc
  LIBS covis_hls_match covis_match
  LABELS unit)
