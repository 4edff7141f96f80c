# The matcher HLS kernel as native C-simulation (covis_hls_match_kernel: the synthesizable source only) and its
# host-side wrapper (covis_hls_match: stream packing, tiling, RunMatchCsim).
add_library(covis_hls_match_kernel STATIC match_accel.cc)
target_link_libraries(covis_hls_match_kernel PUBLIC covis_hls_common covis_match_regs)
covis_target_defaults(covis_hls_match_kernel)
# The HLS pragmas and loop labels are for Vitis; g++ only needs to not warn about them.
target_compile_options(covis_hls_match_kernel PRIVATE -Wno-unknown-pragmas -Wno-unused-label)

add_library(covis_hls_match STATIC match_csim.cc)
target_link_libraries(covis_hls_match PUBLIC covis_hls_match_kernel covis_core)
covis_target_defaults(covis_hls_match)
