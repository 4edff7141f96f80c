add_library(covis_fast STATIC
  fast9.cc
  fast9_simd.cc
)
target_link_libraries(covis_fast PUBLIC covis_core)
covis_target_defaults(covis_fast)
