covis_add_gtest(eval_test SOURCES eval/trajectory_test.cc eval/metrics_test.cc LIBS covis_eval LABELS unit)
