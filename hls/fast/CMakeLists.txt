# The FAST HLS kernel as native C-simulation (covis_hls_fast_kernel: the synthesizable source only). Its host side
# lives outside hls/: the stream formats in drivers/fast/fast_records, the C-simulation runner in sim/fast.
add_library(covis_hls_fast_kernel STATIC fast_accel.cc)
target_link_libraries(covis_hls_fast_kernel PUBLIC covis_hls_common covis_fast_regs)
covis_target_defaults(covis_hls_fast_kernel)
# The HLS pragmas are for Vitis; g++ only needs to not warn about them.
target_compile_options(covis_hls_fast_kernel PRIVATE -Wno-unknown-pragmas)
