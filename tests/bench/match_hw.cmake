# Simulated fabric time of the matcher IP (Verilator twin cycle counts at 150 MHz; sim/match).
if(TARGET covis_sim_match)
  covis_add_benchmark(match_twin_bench
    SOURCES match_hw/match_twin_bench.cc ../cosim/match/shot_descriptors.cc ../unit/match/real_descriptors.cc
    LIBS covis_sim_match covis_match covis_recognize)
endif()
