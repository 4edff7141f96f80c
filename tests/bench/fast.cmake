covis_add_benchmark(fast9_bench SOURCES fast9_bench.cc LIBS covis_fast ${OpenCV_LIBS})
