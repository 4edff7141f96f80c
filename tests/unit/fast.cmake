covis_add_gtest(fast9_test SOURCES fast9_test.cc LIBS covis_fast LABELS unit)
covis_add_gtest(fast_accel_test SOURCES fast_accel_test.cc LIBS covis_hls_fast LABELS unit)
