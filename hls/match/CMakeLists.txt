# The matcher HLS kernel as native C-simulation (the synthesizable source only; its host wrapper, RunMatchCsim, is
# sim/match/match_csim.*).
add_library(covis_hls_match_kernel STATIC match_accel.cc)
target_link_libraries(covis_hls_match_kernel PUBLIC covis_hls_common covis_match_regs)
covis_target_defaults(covis_hls_match_kernel)
# The HLS pragmas and loop labels are for Vitis; g++ only needs to not warn about them.
target_compile_options(covis_hls_match_kernel PRIVATE -Wno-unknown-pragmas -Wno-unused-label)
