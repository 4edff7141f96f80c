covis_add_gtest(fast9_test SOURCES fast9_test.cc LIBS covis_fast LABELS unit)
