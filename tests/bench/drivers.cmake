# The accelerators through their drivers on the PL twin: simulated fabric time per call and the twin's own speed.
if(COVIS_WITH_TWIN AND TARGET covis_match_driver AND TARGET covis_fast_detector AND TARGET covis_recognize)
  covis_add_benchmark(pl_twin_bench
    SOURCES drivers/pl_twin_bench.cc ../cosim/match/shot_descriptors.cc ../unit/match/real_descriptors.cc
    LIBS covis_fast_detector covis_match covis_recognize)
endif()
