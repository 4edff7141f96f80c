# Recognition with the correspondence search on the matcher's twin: covis::Matcher with --accel sim (its
# accelerated engine on the PL twin).
if(COVIS_WITH_TWIN AND TARGET covis_match_driver AND TARGET covis_recognize)
  covis_add_gtest(recognize_accel_test SOURCES recognize/recognize_accel_test.cc
                  LIBS covis_recognize covis_match LABELS cosim TIMEOUT 900)
endif()
