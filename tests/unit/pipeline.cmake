# The demo's cosimulation checks (sw/cosim): the matcher check against a fake board engine that can lie.
if(TARGET covis_cosim)
  covis_add_gtest(cosim_matcher_test SOURCES pipeline/cosim_matcher_test.cc LIBS covis_cosim LABELS unit)
endif()
