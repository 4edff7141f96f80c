add_library(covis_match STATIC
  bf_engine.cc
  engine_registry.cc
  knn_filters.cc
  knn_golden.cc
  matcher.cc
  quantize.cc
)
target_link_libraries(covis_match PUBLIC covis_core)
covis_target_defaults(covis_match)

target_sources(covis PRIVATE match_command.cc)
target_link_libraries(covis PRIVATE covis_match covis_cli_args covis_cli_accel)
