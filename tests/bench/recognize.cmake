# Correspondence grouping: whole pipeline per search backend / thread count (stage counters) and the search alone.
covis_add_benchmark(recognize_bench SOURCES recognize/recognize_bench.cc LIBS covis_recognize)
