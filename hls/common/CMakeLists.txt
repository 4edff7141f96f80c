# Header-only: the Vitis HLS type shim for native C-simulation.
add_library(covis_hls_common INTERFACE)
target_include_directories(covis_hls_common INTERFACE ${PROJECT_SOURCE_DIR})
