add_library(covis_eval STATIC
  trajectory.cc
  association.cc
  alignment.cc
  metrics.cc
)
target_link_libraries(covis_eval PUBLIC covis_core)
covis_target_defaults(covis_eval)

