# Matcher: bf vs cv::BFMatcher vs FLANN (LSH / kd-trees) on real ORB and SHOT352 descriptors, with recall.
covis_add_benchmark(match_bench SOURCES match/match_bench.cc LIBS covis_match covis_recognize ${OpenCV_LIBS})
