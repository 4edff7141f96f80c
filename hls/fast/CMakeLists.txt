# The FAST HLS kernel as native C-simulation (covis_hls_fast_kernel: the synthesizable source only) and its
# host-side wrapper (covis_hls_fast: stream packing, record decoding, RunFastAccelCsim).
add_library(covis_hls_fast_kernel STATIC fast_accel.cc)
target_link_libraries(covis_hls_fast_kernel PUBLIC covis_hls_common covis_fast_regs)
covis_target_defaults(covis_hls_fast_kernel)
# The HLS pragmas are for Vitis; g++ only needs to not warn about them.
target_compile_options(covis_hls_fast_kernel PRIVATE -Wno-unknown-pragmas)

add_library(covis_hls_fast STATIC fast_csim.cc)
target_link_libraries(covis_hls_fast PUBLIC covis_hls_fast_kernel covis_fast ${OpenCV_LIBS})
covis_target_defaults(covis_hls_fast)
