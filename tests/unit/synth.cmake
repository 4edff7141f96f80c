covis_add_gtest(synth_test SOURCES synth/synth_sequence_test.cc LIBS covis_synth covis_eval LABELS unit)
