add_library(covis_fast STATIC
  fast9.cc
  fast9_simd.cc
  fast_output.cc
)
target_link_libraries(covis_fast PUBLIC covis_core)
covis_target_defaults(covis_fast)

# `covis fast`. The rtl backend needs the FAST Verilator twin (sim/fast, added after sw/); without it the backend
# reports that it is not built.
target_sources(covis PRIVATE fast_command.cc)
target_link_libraries(covis PRIVATE covis_fast covis_hls_fast)
if(EXISTS ${PROJECT_SOURCE_DIR}/sim/fast/CMakeLists.txt)
  target_link_libraries(covis PRIVATE covis_sim_fast)
  target_compile_definitions(covis PRIVATE COVIS_HAVE_FAST_TWIN=1)
endif()
