add_library(covis_fast STATIC
  fast9.cc
  fast9_simd.cc
  fast_output.cc
)
target_link_libraries(covis_fast PUBLIC covis_core)
covis_target_defaults(covis_fast)

# `covis fast`: through the accelerated FAST API of the driver layer (drivers/fast), so --accel picks the board,
# the PL twin or software.
target_sources(covis PRIVATE fast_command.cc)
target_link_libraries(covis PRIVATE covis_fast covis_fast_driver covis_cli_accel)
