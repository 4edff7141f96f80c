# orb_patch_accel RTL alone (hw/ip/orb/rtl/orb_patch_*.sv), Verilated, on sim::DdrModel with random back-pressure:
# == the golden model per mode and through the whole per-level ORB flow. Default suite: graf1 + one KITTI frame +
# edge cases (label cosim); all real images at 500 and 1000 features: label slow.
if(COVIS_ORB_PATCH_RTL_SOURCES AND COVIS_WITH_TWIN)
  add_library(covis_orb_patch_vmodel STATIC)
  verilate(covis_orb_patch_vmodel OPT_SLOW ${COVIS_VERILATOR_OPT_SLOW}
    SOURCES ${COVIS_ORB_PATCH_LINT_WAIVERS} ${COVIS_ORB_PATCH_RTL_SOURCES}
    TOP_MODULE orb_patch_accel
    PREFIX Vorb_patch_accel
    VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${COVIS_PRIM_RTL_DIR})

  add_library(covis_orb_patch_rtl_harness STATIC
    orb_patch/orb_patch_harness.cc orb_patch/orb_patch_flow.cc)
  target_link_libraries(covis_orb_patch_rtl_harness
    PUBLIC covis_ddr_model covis_orb covis_core covis_orb_patch_regs GTest::gtest PRIVATE covis_orb_patch_vmodel)
  target_include_directories(covis_orb_patch_rtl_harness PRIVATE
    ${CMAKE_CURRENT_BINARY_DIR}/CMakeFiles/covis_orb_patch_vmodel.dir/Vorb_patch_accel.dir)
  covis_target_defaults(covis_orb_patch_rtl_harness)

  covis_add_gtest(orb_patch_rtl_test
    SOURCES orb_patch/orb_patch_rtl_test.cc
    LIBS covis_orb_patch_rtl_harness
    LABELS cosim
    TIMEOUT 600)
  covis_add_gtest(orb_patch_rtl_slow_test
    SOURCES orb_patch/orb_patch_rtl_slow_test.cc
    LIBS covis_orb_patch_rtl_harness
    LABELS slow
    TIMEOUT 3600)
endif()
