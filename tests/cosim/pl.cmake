# The PL twin: crossbar, stream DMA and DDR model through the device interface (loopback top), and the FAST
# accelerator through the driver when the FAST RTL is in the build.
if(NOT COVIS_WITH_TWIN)
  return()
endif()
covis_add_gtest(pl_twin_test SOURCES pl/pl_twin_test.cc LIBS covis_sim_device LABELS cosim TIMEOUT 300)
if(TARGET covis_fast_regs AND EXISTS ${PROJECT_SOURCE_DIR}/hw/top/rtl/pl_fast_top.sv)
  covis_add_gtest(fast_driver_test SOURCES pl/fast_driver_test.cc LIBS covis_fast_detector covis_fast_driver LABELS cosim
                  TIMEOUT 600)
endif()
if(TARGET covis_match_driver AND EXISTS ${PROJECT_SOURCE_DIR}/hw/top/rtl/pl_match_top.sv)
  covis_add_gtest(match_driver_test SOURCES pl/match_driver_test.cc ../unit/match/real_descriptors.cc
                  LIBS covis_match LABELS cosim TIMEOUT 600)
  covis_add_gtest(match_accelerator_test SOURCES pl/match_accelerator_test.cc ../unit/match/real_descriptors.cc
                  LIBS covis_match LABELS cosim TIMEOUT 300)
endif()
