# covis::Matcher: the golden model, the exact software engine, FLANN, and the accelerated engine on the matcher
# driver (match_accel_engine.*, the only files here that include drivers/).
add_library(covis_match STATIC
  bf_engine.cc
  knn_filters.cc
  knn_golden.cc
  match_accel_engine.cc
  matcher.cc
  quantize.cc
)
target_link_libraries(covis_match PUBLIC covis_core covis_accel covis_match_driver)
covis_target_defaults(covis_match)

