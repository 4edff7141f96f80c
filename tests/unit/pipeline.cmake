# The demo's cosimulation checks (sw/pipeline): the matcher check against a fake board engine that can lie.
if(TARGET covis_pipeline)
  covis_add_gtest(cosim_matcher_test SOURCES pipeline/cosim_matcher_test.cc LIBS covis_pipeline LABELS unit)
endif()
