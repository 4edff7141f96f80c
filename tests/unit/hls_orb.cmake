# HLS C-simulation of the ORB kernels (hls/orb) against the golden model (sw/orb): the kernels through their
# host-side wrappers (sim/orb), and the whole frame through the accelerated schedule (sw/cosim/orb_hls.h).
if(TARGET covis_sim_orb)
  covis_add_gtest(orb_level_accel_test SOURCES hls_orb/orb_level_accel_test.cc LIBS covis_sim_orb covis_orb LABELS unit)
  covis_add_gtest(orb_patch_accel_test SOURCES hls_orb/orb_patch_accel_test.cc LIBS covis_sim_orb covis_orb LABELS unit)
  target_include_directories(orb_patch_accel_test PRIVATE ${COVIS_GENERATED_DIR}/hls/orb)
  # The test calls the kernel's angle quantiser (hls/orb/orb_angle.h) directly; its HLS pragmas are for Vitis.
  target_compile_options(orb_patch_accel_test PRIVATE -Wno-unknown-pragmas)
  covis_add_gtest(orb_csim_test SOURCES hls_orb/orb_csim_test.cc LIBS covis_cosim LABELS unit)
  # The full ORB image list (graf1-6, box, box_in_scene, 20 KITTI frames, the RGB-D pair) at 500 and 1000 features.
  add_test(NAME hls_orb_frame_full COMMAND orb_csim_test --gtest_filter=OrbCsimTest.WholeFrameEqualsGoldenOnRealImages)
  set_tests_properties(hls_orb_frame_full PROPERTIES LABELS slow TIMEOUT 3600
    ENVIRONMENT "COVIS_HLS_ORB_FULL=1;COVIS_SOURCE_DIR=${PROJECT_SOURCE_DIR}" SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]")

  # The Vitis-style testbench (hls_orb/orb_accel_tb.cc, csim_design in hls/orb's Tcl scripts), run natively.
  add_executable(hls_orb_accel_tb hls_orb/orb_accel_tb.cc)
  target_link_libraries(hls_orb_accel_tb PRIVATE covis_cosim ${OpenCV_LIBS})
  covis_target_defaults(hls_orb_accel_tb)
  add_test(NAME hls_orb_accel_tb COMMAND hls_orb_accel_tb)
  set_tests_properties(hls_orb_accel_tb PROPERTIES LABELS unit TIMEOUT 300)
endif()
