# Recognition through the match accelerator's twin (needs sim/match and sw/match in this build).
if(TARGET covis_sim_match AND TARGET covis_match)
  covis_add_gtest(recognize_accel_test SOURCES recognize/recognize_accel_test.cc ${COVIS_RECOGNIZE_TWIN_SOURCE}
                  LIBS covis_recognize covis_sim_match LABELS cosim TIMEOUT 900)
endif()
