# sim/pl pieces below the twin tops: the DDR model (random stalls, AXI valid rules).
if(TARGET covis_sim_pl)
  covis_add_gtest(ddr_model_test SOURCES sim_pl/ddr_model_test.cc LIBS covis_sim_pl LABELS unit)
endif()
