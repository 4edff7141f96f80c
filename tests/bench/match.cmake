# Matcher: bf vs cv::BFMatcher vs FLANN (LSH / kd-trees) on real ORB and SHOT352 descriptors, with recall.
covis_add_benchmark(match_bench SOURCES match/match_bench.cc LIBS covis_match covis_recognize ${OpenCV_LIBS})
if(TARGET covis_sim_match)  # the fabric rows of the same table, from the twin
  target_link_libraries(match_bench PRIVATE covis_sim_match)
  target_compile_definitions(match_bench PRIVATE COVIS_MATCH_BENCH_TWIN=1)
endif()
