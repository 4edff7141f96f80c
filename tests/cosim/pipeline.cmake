# The demo's cosimulation checks on the twin (sw/pipeline): ORB with the FAST IP per level on the PL twin.
if(TARGET covis_pipeline AND TARGET covis_fast_regs)
  covis_add_gtest(cosim_orb_test SOURCES pipeline/cosim_orb_test.cc LIBS covis_pipeline LABELS cosim TIMEOUT 600)
endif()
