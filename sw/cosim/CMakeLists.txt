# The golden == HLS C-sim == RTL tools: the demo's checked matcher (cosim_matcher: every accelerated k-NN compared
# with the exact software search, on the board or the twin) and, with the twin, each kernel's whole computation on
# its HLS C-simulation and the checks `covis cosim <kernel>` runs (FAST adds its sources in sw/cosim/fast.cmake). The
# one part of sw/ besides the seam and the CLI that includes sim/.
add_library(covis_cosim STATIC cosim_matcher.cc)
target_link_libraries(covis_cosim PUBLIC covis_core covis_accel covis_match)
covis_target_defaults(covis_cosim)

if(COVIS_WITH_TWIN)
  target_sources(covis_cosim PRIVATE orb_hls.cc orb_cosim.cc match_cosim.cc)
  target_link_libraries(covis_cosim PUBLIC covis_orb covis_sim_orb covis_sim_device covis_sim_match covis_match_csim
                        covis_recognize)
  covis_include_module_files()
endif()
