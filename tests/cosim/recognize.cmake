# Recognition with the correspondence search on the matcher's twin: covis::Matcher "sim" engine, registered by the
# matcher driver (drivers/match) or, in builds from before it, by sim/match's direct twin registration.
if(TARGET covis_match_driver AND EXISTS ${PROJECT_SOURCE_DIR}/drivers/match/match_engine_registration.cc)
  covis_add_gtest(recognize_accel_test
                  SOURCES recognize/recognize_accel_test.cc ${PROJECT_SOURCE_DIR}/drivers/match/match_engine_registration.cc
                  LIBS covis_recognize covis_match_driver LABELS cosim TIMEOUT 900)
elseif(TARGET covis_sim_match AND EXISTS ${PROJECT_SOURCE_DIR}/sim/match/match_sim_registration.cc)
  covis_add_gtest(recognize_accel_test
                  SOURCES recognize/recognize_accel_test.cc ${PROJECT_SOURCE_DIR}/sim/match/match_sim_registration.cc
                  LIBS covis_recognize covis_sim_match LABELS cosim TIMEOUT 900)
endif()
