# orb_level_accel RTL against the golden model, standalone (the IP on a DdrModel, no PL top). Default suite: graf1
# and one KITTI frame with all 8 levels chained, odd synthetic sizes, error paths, with and without random DDR
# stalls; the whole real data set is the slow sweep.
if(COVIS_ORB_LEVEL_RTL_SOURCES AND COVIS_WITH_TWIN)
  add_library(covis_orb_level_vmodel STATIC)
  verilate(covis_orb_level_vmodel SOURCES ${COVIS_ORB_LEVEL_RTL_SOURCES} TOP_MODULE orb_level_accel
           PREFIX Vorb_level_accel OPT_SLOW ${COVIS_VERILATOR_OPT_SLOW}
           VERILATOR_ARGS -Wall -O3 --x-assign fast --x-initial fast -I${COVIS_PRIM_RTL_DIR}
                          ${COVIS_ORB_LEVEL_LINT_WAIVERS})
  # The DDR model alone: the standalone IP needs none of the verilated PL tops of covis_sim_pl.
  add_library(covis_orb_level_harness STATIC orb_level/orb_level_harness.cc orb_level/orb_level_checks.cc)
  target_link_libraries(covis_orb_level_harness
    PUBLIC covis_ddr_model covis_core covis_orb covis_fast GTest::gtest
    PRIVATE covis_orb_level_vmodel covis_orb_level_regs)
  covis_target_defaults(covis_orb_level_harness)
  # Verilator 5.006's runtime headers trip -Wunused-parameter in the one file that includes them.
  set_source_files_properties(orb_level/orb_level_harness.cc PROPERTIES COMPILE_OPTIONS -Wno-unused-parameter)
  covis_add_gtest(orb_level_rtl_test SOURCES orb_level/orb_level_rtl_test.cc
                  LIBS covis_orb_level_harness covis_orb_level_regs LABELS cosim TIMEOUT 900)
  covis_add_gtest(orb_level_rtl_sweep_test SOURCES orb_level/orb_level_rtl_sweep_test.cc
                  LIBS covis_orb_level_harness LABELS slow TIMEOUT 7200)
endif()
