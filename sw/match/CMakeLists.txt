add_library(covis_match STATIC
  knn_golden.cc
  quantize.cc
)
target_link_libraries(covis_match PUBLIC covis_core)
covis_target_defaults(covis_match)
