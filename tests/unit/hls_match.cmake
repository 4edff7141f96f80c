# HLS C-simulation of the matcher kernel (hls/match, run by sim/match/match_csim) against the golden model (sw/match).
covis_add_gtest(hls_match_test
  SOURCES hls_match/match_accel_test.cc match/real_descriptors.cc
  LIBS covis_match_csim covis_match
  LABELS unit)

# The Vitis-style C-simulation testbench (hls/match/match_accel_tb.cc, csim_design in hls/match/script.tcl).
add_executable(match_accel_tb ${PROJECT_SOURCE_DIR}/hls/match/match_accel_tb.cc)
target_link_libraries(match_accel_tb PRIVATE covis_hls_match_kernel)
covis_target_defaults(match_accel_tb)
add_test(NAME match_accel_tb COMMAND match_accel_tb)
set_tests_properties(match_accel_tb PROPERTIES LABELS unit TIMEOUT 120)
