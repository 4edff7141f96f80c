# Matcher cosimulation: golden == HLS C-sim == RTL twin on real ORB and SHOT352 descriptors (sim/match, hls/match),
# and covis::Matcher with --accel sim (its accelerated engine on the PL twin).
if(TARGET covis_sim_match)
  covis_add_gtest(match_cosim_test
    SOURCES match/match_cosim_test.cc match/shot_descriptors.cc ../unit/match/real_descriptors.cc
    LIBS covis_sim_match covis_match_csim covis_match covis_recognize
    LABELS cosim
    TIMEOUT 900)
  covis_add_gtest(matcher_sim_backend_test
    SOURCES match/matcher_sim_backend_test.cc ../unit/match/real_descriptors.cc
    LIBS covis_match
    LABELS cosim)
endif()
