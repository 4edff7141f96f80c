# SfM with the front-end kernels in the PL twin (--accel sim) against the software path: covis::Matcher's and
# covis::Orb's accelerated engines (sw/match/match_accel_engine.*, sw/orb/orb_accel_engine.*). Both twins are
# needed: without one of them the accelerated path would not run the whole front end on the fabric.
if(TARGET covis_match_driver AND TARGET covis_orb_driver AND COVIS_WITH_TWIN)
  add_library(covis_sfm_accel_compare STATIC sfm/sfm_accel_compare.cc)
  target_link_libraries(covis_sfm_accel_compare PUBLIC covis_sfm GTest::gtest)
  covis_target_defaults(covis_sfm_accel_compare)
  set(_sfm_accel_libs covis_sfm_accel_compare covis_sfm)
  # A generated 6-frame sequence and the first 10 KITTI frames: about a minute of host CPU (twin + both paths).
  covis_add_gtest(sfm_accel_test SOURCES sfm/sfm_accel_test.cc
                  LIBS ${_sfm_accel_libs} covis_synth LABELS cosim TIMEOUT 900)
  # Random DDR faults of the twin across 8 KITTI frames (default suite) and the whole sequence (slow).
  covis_add_gtest(sfm_fault_injection_test SOURCES sfm/sfm_fault_injection_test.cc
                  LIBS covis_sfm LABELS cosim TIMEOUT 900)
  covis_add_gtest(sfm_fault_injection_kitti_test SOURCES sfm/sfm_fault_injection_test.cc
                  LIBS covis_sfm LABELS slow TIMEOUT 7200)
  target_compile_definitions(sfm_fault_injection_kitti_test PRIVATE COVIS_FAULT_FRAMES=0)
  # The whole of kitti07-mini: tens of minutes.
  covis_add_gtest(sfm_accel_kitti_test SOURCES sfm/sfm_accel_kitti_test.cc
                  LIBS ${_sfm_accel_libs} LABELS slow TIMEOUT 7200)
endif()
